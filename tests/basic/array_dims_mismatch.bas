DIM a(2,2)
a(1) = 1
