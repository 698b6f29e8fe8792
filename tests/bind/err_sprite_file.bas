' sprite misuse: File not found
SPRITE LOAD "missing.spr"
