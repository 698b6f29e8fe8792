' sprite misuse: 321 is invalid (valid is 1 to 320)
MODE 2
DIM INTEGER p%(3)
SPRITE LOADARRAY 1, 321, 1, p%()
