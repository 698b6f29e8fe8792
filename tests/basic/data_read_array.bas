DIM a%(3)
READ a%()
PRINT a%(0); a%(3)
DATA 4,5,6,7
