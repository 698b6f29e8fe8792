' FRAME misuse: 10 is invalid (valid is 2 to 9)
FRAME CREATE
FRAME BOX 70, 0, 10, 10
