DIM INTEGER n = 5, m = n * 2
DIM s$ = "hi"
DIM f! = 1 / 4
PRINT n; m; s$; f!
