' FRAME misuse: Box too narrow
FRAME CREATE
FRAME BOX 0, 0, 5, 10, 3
