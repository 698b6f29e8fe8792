' sprite misuse: Array Dimensions
DIM INTEGER p%(2)
SPRITE LOADARRAY 1, 2, 2, p%()
