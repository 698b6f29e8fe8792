DIM a(10)
a(10) = 1: PRINT a(10)
a(11) = 2
