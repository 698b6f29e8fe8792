' an error inside EVAL's expression is reported at the program line
x = 1
PRINT EVAL("x +")
