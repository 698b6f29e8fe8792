' MEMORY COPY and MEMORY SET (BYTE, SHORT, WORD, INTEGER, FLOAT, with
' their increments) and MEMORY PACK / UNPACK on variables' addresses
DIM a%(5) = (10, 20, 30, 40, 50, 60)
DIM b%(5)
pa% = PEEK(VARADDR a%()) : pb% = PEEK(VARADDR b%())
MEMORY COPY INTEGER pa%, pb%, 3, 2
PRINT b%(0); b%(1); b%(2); b%(3)
MEMORY COPY INTEGER pa%, pb%, 3, , 2
PRINT b%(0); b%(1); b%(2); b%(3); b%(4); b%(5)
MEMORY COPY INTEGER pa%, pa% + 8, 5
PRINT a%(0); a%(1); a%(2); a%(3); a%(4); a%(5)
s$ = "abcdef" : t$ = STRING$(6, "-")
ps% = PEEK(VARADDR s$) : pt% = PEEK(VARADDR t$)
MEMORY COPY ps% + 1, pt% + 1, 3
PRINT t$
MEMORY COPY ps% + 1, pt% + 1, 3, 2
PRINT t$
MEMORY SET BYTE pt% + 1, 65, 2
MEMORY SET pt% + 4, 66, 1
PRINT t$
DIM f(3) = (1.5, 2.5, 3.5, 4.5)
DIM g(3)
MEMORY COPY FLOAT PEEK(VARADDR f()), PEEK(VARADDR g()), 4
PRINT g(0); g(1); g(2); g(3)
MEMORY SET FLOAT PEEK(VARADDR g()), 0.25, 2, 2
PRINT g(0); g(1); g(2); g(3)
DIM c%(1)
pc% = PEEK(VARADDR c%())
MEMORY SET SHORT pc%, &H0101, 4
MEMORY SET WORD pc% + 8, &HFFFFFFFF, 1
PRINT c%(0); c%(1)
MEMORY SET INTEGER pc%, -5, 2
PRINT c%(0); c%(1)
MEMORY SET INTEGER pa%, 0, 3, 2
PRINT a%(0); a%(1); a%(2); a%(3); a%(4); a%(5)
' a count of 0 or less does nothing, whatever the addresses
MEMORY COPY 0, 0, 0
MEMORY SET BYTE 0, 1, -1
DIM v%(9) = (1, 0, 1, 1, 0, 0, 0, 1, 1, 1)
DIM pk%(1), u%(9)
MEMORY PACK v%(), pk%(), 10, 1
PRINT pk%(0)
MEMORY UNPACK pk%(), u%(), 10, 1
FOR i = 0 TO 9 : PRINT u%(i); : NEXT : PRINT
DIM h%(3) = (1, 2, 15, 16)
MEMORY PACK h%(), pk%(), 4, 4
PRINT pk%(0)
h%(2) = 300
MEMORY PACK h%(), PEEK(VARADDR pk%()), 3, 8
PRINT pk%(0)
h%(0) = 1 : h%(1) = 65541
MEMORY PACK h%(), pk%(), 2, 16
PRINT pk%(0)
h%(1) = 2
MEMORY PACK PEEK(VARADDR h%()), pk%(), 2, 32
PRINT pk%(0)
MEMORY UNPACK pk%(), u%(), 5, 8
PRINT u%(0); u%(1); u%(2); u%(3); u%(4)
ON ERROR SKIP : MEMORY PACK v%(), pk%(), 10, 3 : PRINT MM.ERRMSG$
ON ERROR SKIP : MEMORY PACK v%(), pk%(), 100, 1 : PRINT MM.ERRMSG$
ON ERROR SKIP : MEMORY PACK v%(), pk%(), 10, 16 : PRINT MM.ERRMSG$
ON ERROR SKIP : MEMORY PACK v%(), pk%(), 10 : PRINT MM.ERRMSG$
