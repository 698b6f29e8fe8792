' sprite misuse: Buffer already in use
DIM INTEGER p%(3)
SPRITE LOADARRAY 1, 2, 2, p%()
SPRITE LOADARRAY 1, 2, 2, p%()
