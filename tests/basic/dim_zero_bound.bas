DIM a(0)
