' PEEK and POKE through VARADDR as on the device: integers and floats are
' 8 little-endian bytes, array elements follow each other, a string is its
' length byte then its characters; WORD/SHORT/INTEGER/FLOAT round the
' address down to their size. The first address raymite hands out is
' &H20000000 (docs/ARCHITECTURE.md, the memory model).
DIM a%(3) = (1, 258, -1, &H0102030405060708)
p% = PEEK(VARADDR a%())
PRINT HEX$(p%)
PRINT PEEK(VARADDR a%(1)) - p%; PEEK(VARADDR a%(3)) - p%
PRINT PEEK(BYTE p% + 8); PEEK(BYTE p% + 9); PEEK(INT8 p% + 16)
PRINT PEEK(SHORT p% + 8); PEEK(WORD p% + 16)
PRINT HEX$(PEEK(INTEGER p% + 24)); PEEK(INTEGER p% + 17)
PRINT HEX$(PEEK(WORD p% + 26)); PEEK(SHORT p% + 25)
PRINT PEEK(p% >> 16, (p% AND &HFFFF) + 9)
s$ = "ABC"
q% = PEEK(VARADDR s$)
PRINT PEEK(BYTE q%); PEEK(BYTE q% + 1); PEEK(BYTE q% + 3); PEEK(VAR s$, 2)
POKE VAR s$, 0, 2
PRINT s$; LEN(s$)
POKE BYTE q% + 1, 97
PRINT s$
POKE q% >> 16, (q% AND &HFFFF) + 2, 98
PRINT s$
f = 1.5
r% = PEEK(VARADDR f)
PRINT HEX$(PEEK(INTEGER r%))
POKE INTEGER r%, &H4004000000000000
PRINT f
POKE FLOAT r%, -0.75
PRINT PEEK(FLOAT r%); f
POKE SHORT p%, &H1234
PRINT HEX$(a%(0))
POKE WORD p%, &HFFFFFFFF
PRINT a%(0)
PRINT PEEK(VAR a%(), 8); PEEK(VAR a%(1), -8)
POKE VAR a%(), 8, 5
PRINT a%(1)
n% = q%
PRINT PEEK(BP n%); PEEK(BP n%); n% - q%
DIM w%(1) = (&H0004000300020001, 0)
n% = PEEK(VARADDR w%())
PRINT PEEK(SP n%); PEEK(SP n%); PEEK(WP n%); n% - PEEK(VARADDR w%())
' the same variable keeps its address; another gets another
PRINT PEEK(VARADDR s$) = q%; PEEK(VARADDR f) = r%; PEEK(VARADDR w%()) = p%
' a string array: elements LENGTH + 1 bytes apart
DIM t$(2) LENGTH 5
t$(1) = "xy"
u% = PEEK(VARADDR t$())
PRINT PEEK(VARADDR t$(1)) - u%; PEEK(BYTE u% + 6); CHR$(PEEK(BYTE u% + 8))
