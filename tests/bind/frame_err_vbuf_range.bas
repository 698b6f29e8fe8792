' FRAME misuse: 10001 is invalid (valid is 1 to 10000)
FRAME CREATE
FRAME BOX 0, 0, 9, 9
FRAME VBUF 1, 10001, 10
