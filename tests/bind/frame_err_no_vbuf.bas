' FRAME misuse: Panel has no virtual buffer
FRAME CREATE
FRAME BOX 0, 0, 10, 10
FRAME SCROLL 1, 0, 0
