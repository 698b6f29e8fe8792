' sprite misuse: Maximum of 64 sprites
SPRITE LOAD "two.spr", 64
