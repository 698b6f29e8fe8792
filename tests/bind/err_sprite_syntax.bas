' sprite misuse: Invalid syntax
SPRITE SHOW 1, 0, 0
