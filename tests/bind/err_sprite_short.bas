' sprite misuse: Sprite file too short at line 7
SPRITE LOAD "short.spr"
