' FRAME misuse: 2 is invalid (valid is 1 to 1)
FRAME CREATE
FRAME BOX 0, 0, 10, 10
FRAME PRINT 2, "x"
