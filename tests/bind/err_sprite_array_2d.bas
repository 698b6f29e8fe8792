' sprite misuse: Argument 4 must be a 1D numerical array
DIM INTEGER p%(1, 1)
SPRITE LOADARRAY 1, 2, 2, p%()
