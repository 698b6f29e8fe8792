' FRAME misuse: Cannot change a constant
CONST k = 1
FRAME CREATE
FRAME BOX 0, 0, 10, 10
FRAME INPUT 1, k
