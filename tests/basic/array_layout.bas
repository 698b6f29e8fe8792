DIM a(1,2)
READ a()
PRINT a(1,0); a(0,2); a(1,2)
DATA 1,2,3,4,5,6
