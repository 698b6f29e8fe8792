DIM a(3, 5)
PRINT BOUND(a()); BOUND(a(), 2); BOUND(a(), 3); BOUND(a(), 0)
