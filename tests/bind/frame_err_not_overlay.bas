' FRAME misuse: Not an overlay panel
FRAME CREATE
FRAME BOX 0, 0, 10, 10
FRAME SHOW 1, 0, 0
