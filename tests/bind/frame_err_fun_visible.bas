' FRAME misuse: Panel 1 is not an overlay
FRAME CREATE
FRAME BOX 0, 0, 10, 10
PRINT FRAME(VISIBLE 1)
