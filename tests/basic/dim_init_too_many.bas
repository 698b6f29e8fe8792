OPTION BASE 1
DIM a%(3) = (1, 2, 3, 4)
