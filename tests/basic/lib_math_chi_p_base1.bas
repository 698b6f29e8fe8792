' MATH(CHI_P) under OPTION BASE 1: df = (cols - 1) * (rows - 1) still
' (chi = 4, df 1: p = 0.0455 by the survival function -> the 5 % step, in python)
OPTION BASE 1
DIM t(2, 2) : t(1, 1) = 20 : t(1, 2) = 30 : t(2, 1) = 30 : t(2, 2) = 20
PRINT MATH(CHI t()); MATH(CHI_P t())
