DIM a()
