' FRAME misuse: Invalid syntax
FRAME CREATE
FRAME BOX 0, 0, 10, 10
FRAME PRINT 1, "a", 0, WRAP, 5
