DIM a(5)
a(1) = 3
ERASE a
DIM a(2)
PRINT a(1)
x = 1
ERASE x, a()
PRINT x
ERASE nothere
