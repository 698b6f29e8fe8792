' FRAME misuse: -1 is invalid (valid is 0 to 16777215)
FRAME CREATE
FRAME BOX 0, 0, 10, 10
FRAME COLOUR 1, -1
