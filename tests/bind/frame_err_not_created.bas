' FRAME misuse: Frame not created
FRAME BOX 0, 0, 10, 10
