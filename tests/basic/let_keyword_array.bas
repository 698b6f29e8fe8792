DIM a(2)
LET a(1) = 4
PRINT a(1)
