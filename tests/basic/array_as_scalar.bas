DIM a(2)
a = 1
