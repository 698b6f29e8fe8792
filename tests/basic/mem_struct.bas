' VARADDR of structures and members: one block in the TYPE's layout
' (numbers 8-aligned, strings LENGTH + 1, the size padded to 8), so PEEK
' and MEMORY COPY reach members as on the device
TYPE pt
  x AS INTEGER
  y AS FLOAT
  n AS STRING LENGTH 5
END TYPE
DIM p AS pt
p.x = 258 : p.y = 1.5 : p.n = "ab"
a% = PEEK(VARADDR p)
PRINT PEEK(VARADDR p.x) - a%; PEEK(VARADDR p.y) - a%; PEEK(VARADDR p.n) - a%
PRINT PEEK(BYTE a% + 1); PEEK(FLOAT a% + 8); PEEK(BYTE a% + 16); CHR$(PEEK(BYTE a% + 17))
DIM q(2) AS pt
PRINT PEEK(VARADDR q(1).x) - PEEK(VARADDR q()); PEEK(VARADDR q(2).n) - PEEK(VARADDR q())
MEMORY COPY a%, PEEK(VARADDR q(1)), 24
PRINT q(1).x; q(1).y; " "; q(1).n
POKE VAR p.n, 1, ASC("Z")
PRINT p.n
ON ERROR SKIP : PRINT PEEK(BYTE PEEK(VARADDR q()) + 72) : PRINT MM.ERRMSG$
