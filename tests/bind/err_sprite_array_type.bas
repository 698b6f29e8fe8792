' sprite misuse: Argument 4 must be a 1D numerical array
DIM p$(3)
SPRITE LOADARRAY 1, 2, 2, p$()
