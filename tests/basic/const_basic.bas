CONST A = 5, B$ = "x", C = 2.5
CONST H = &HFF
PRINT A; B$; C; H
A = 6
