'FZ S
DIM a(3)
a() = 1, 2, 3, 4
PRINT a(2)
