' SAVE DATA f$, addr%, n% writes n bytes of memory; LOAD DATA f$, addr%
' reads a whole file into memory. Only bytes inside one variable can be
' read or written (the memory model): a file too big for the variable is
' an error and nothing is written
DIM a%(1) : a%(0) = &H0807060504030201 : a%(1) = -2
SAVE DATA "out.bin", PEEK(VARADDR a%()), 16
DIM b%(1)
LOAD DATA "in16.bin", PEEK(VARADDR b%())
PRINT HEX$(b%(0)); " "; HEX$(b%(1))
ON ERROR SKIP
LOAD DATA "in40.bin", PEEK(VARADDR b%())
PRINT LEFT$(MM.ERRMSG$, 10); " "; HEX$(b%(0))
ON ERROR SKIP
SAVE DATA "big.bin", PEEK(VARADDR a%()), 17
PRINT LEFT$(MM.ERRMSG$, 10); MM.INFO(EXISTS FILE "big.bin")
ON ERROR SKIP
SAVE DATA "zero.bin", PEEK(VARADDR a%()), 0
PRINT MM.ERRMSG$
ON ERROR SKIP
SAVE DATA "rom.bin", 0, 4
PRINT MM.ERRMSG$
ON ERROR SKIP
LOAD DATA "nothere.bin", PEEK(VARADDR b%())
PRINT MM.ERRMSG$
ON ERROR SKIP
SAVE DATA "x.bin", PEEK(VARADDR a%())
PRINT MM.ERRMSG$
ON ERROR SKIP
SAVE DATA "../../outside/x.bin", PEEK(VARADDR a%()), 8
PRINT MM.ERRMSG$
