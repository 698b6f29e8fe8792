' FRAME misuse: Panel not active
FRAME CREATE
FRAME PANEL 3, 1, 1, 5, 5
FRAME PRINT 2, "x"
