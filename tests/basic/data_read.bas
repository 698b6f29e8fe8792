READ a, b$, c
PRINT a; b$; c
READ d, e
PRINT d; e
DATA 1, "two", 3
DATA 5*60, SOLID
