' FRAME misuse: Panel 2 not active
FRAME CREATE
FRAME PANEL 3, 1, 1, 5, 5
PRINT FRAME(PW 2)
