' FRAME misuse: Frame does not exist
FRAME CLOSE
