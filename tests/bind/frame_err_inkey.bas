' FRAME misuse: Frame not created
PRINT FRAME(INKEY)
