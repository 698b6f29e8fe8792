' FRAME misuse: Box too short
FRAME CREATE
FRAME BOX 0, 0, 20, 5, 1, 3
