' PEEK / POKE / MEMORY errors: an address outside every variable is an
' error (saying when it is the device's hardware), never a host access;
' the firmware's alignment and argument checks
DIM a%(3)
CONST k% = 5
f = 1
p% = PEEK(VARADDR a%())
SUB t(e$)
  PRINT e$; ": "; MM.ERRMSG$
END SUB
ON ERROR SKIP : PRINT PEEK(BYTE 0) : t "rom"
ON ERROR SKIP : PRINT PEEK(BYTE &H10000000) : t "flash"
ON ERROR SKIP : PRINT PEEK(WORD &H40050000) : t "peripheral"
ON ERROR SKIP : PRINT PEEK(INTEGER &HE000ED00) : t "ppb"
ON ERROR SKIP : PRINT PEEK(BYTE p% + 32) : t "after the array"
ON ERROR SKIP : PRINT PEEK(BYTE p% - 1) : t "before the array"
ON ERROR SKIP : PRINT PEEK(BYTE -1) : t "minus one"
ON ERROR SKIP : PRINT PEEK(VAR a%(), 32) : t "var offset"
ON ERROR SKIP : POKE SHORT p% + 1, 0 : t "short"
ON ERROR SKIP : POKE WORD p% + 2, 0 : t "word"
ON ERROR SKIP : POKE INTEGER p% + 4, 0 : t "integer"
ON ERROR SKIP : POKE FLOAT p% + 4, 0 : t "float"
ON ERROR SKIP : POKE INTEGER p% + 32, 0 : t "poke outside"
ON ERROR SKIP : POKE BYTE p% : t "poke 1 arg"
ON ERROR SKIP : POKE BYTE p%, 1, 2, 3 : t "poke 4 args"
ON ERROR SKIP : PRINT PEEK(BYTE p%, 1) : t "peek 2 args"
ON ERROR SKIP : PRINT PEEK(VARADDR nosuch) : t "undeclared"
ON ERROR SKIP : PRINT PEEK(VARADDR f()) : t "not an array"
ON ERROR SKIP : PRINT PEEK(VARADDR a%) : t "array without brackets"
ON ERROR SKIP : POKE VAR k%, 0, 1 : t "constant"
ON ERROR SKIP : PRINT PEEK(BP f) : t "bp float"
n% = p% + 1
ON ERROR SKIP : PRINT PEEK(WP n%) : t "wp odd"
ON ERROR SKIP : PRINT PEEK(SP n%) : t "sp odd"
ON ERROR SKIP : PRINT PEEK(VARTBL, 0) : t "vartbl"
ON ERROR SKIP : POKE VARTBL, 0, 1 : t "poke vartbl"
ON ERROR SKIP : PRINT PEEK(PROGMEM, 0) : t "progmem"
ON ERROR SKIP : MEMORY COPY INTEGER p% + 4, p%, 1 : t "copy align"
ON ERROR SKIP : MEMORY COPY p%, p% + 16, 24 : t "copy past the end"
ON ERROR SKIP : MEMORY COPY p%, p% + 8 : t "copy 2 args"
ON ERROR SKIP : MEMORY SET p%, 256, 1 : t "set byte value"
ON ERROR SKIP : MEMORY SET SHORT p% + 1, 1, 1 : t "set short align"
ON ERROR SKIP : MEMORY SET INTEGER p%, 1, 5 : t "set past the end"
ON ERROR SKIP : MEMORY SET BYTE p%, 1, 1, 1 : t "set byte 4 args"
ON ERROR SKIP : MEMORY SHARE HOST 1 : t "share"
' nothing was written by the failed commands
PRINT a%(0); a%(1); a%(2); a%(3)
' a variable's address is gone once the variable is
SUB s
  LOCAL z% = 7
  addr% = PEEK(VARADDR z%)
  PRINT PEEK(INTEGER addr%)
END SUB
s
ON ERROR SKIP : PRINT PEEK(INTEGER addr%) : t "freed local"
ERASE a%
ON ERROR SKIP : PRINT PEEK(BYTE p%) : t "erased"
' a huge count cannot wrap the span check
DIM h%(1)
ph% = PEEK(VARADDR h%())
ON ERROR SKIP : MEMORY SET INTEGER ph%, 1, &H4000000000000000, &HFFFF : t "huge count"
ON ERROR SKIP : MEMORY COPY ph%, ph%, &H7FFFFFFFFFFFFFFF : t "huge copy"
PRINT h%(0); h%(1)
