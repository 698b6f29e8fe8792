DIM INTEGER n
n = 5
n% = n% + 1
PRINT n; n%
