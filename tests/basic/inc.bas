INC a
INC a, 5
INC a, -1.5
s$ = "ab"
INC s$, "cd"
DIM INTEGER k = 1
INC k, 2.6
PRINT a; s$; k
