OPTION BASE 1
DIM a(3)
a(1) = 5: a(3) = 7
PRINT a(1); a(3); BOUND(a(), 0); BOUND(a())
a(0) = 1
