DIM a(3)
PRINT a(-1)
