' sprite misuse: Buffer not in use
SPRITE CLOSE 5
