' CAT s$, n$ appends n$ to s$ (the manual); the firmware's CAT is INC's
' command routine, so it also adds to numbers
s$ = "ab"
CAT s$, "cd"
Cat s$, STR$(12)
PRINT s$; LEN(s$)
n = 1
CAT n, 2.5
CAT n
PRINT n
s$ = SPACE$(250)
CAT s$, "123456"
