DIM a(5)
a(2.5) = 7
PRINT a(3); a(2)
