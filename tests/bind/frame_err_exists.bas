' FRAME misuse: Frame already exists
FRAME CREATE
FRAME CREATE
