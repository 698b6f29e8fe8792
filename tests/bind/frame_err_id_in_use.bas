' FRAME misuse: Panel ID already in use
FRAME CREATE
FRAME BOX 0, 0, 10, 10
FRAME OVERLAY 1, 5, 5
