' FRAME misuse: 3 is invalid (valid is 0 to 2)
FRAME CREATE
FRAME BOX 0, 0, 9, 9
FRAME VBUF 1, 20, 10
FRAME SCROLL 1, 0, 3
