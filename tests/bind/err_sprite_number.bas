' sprite misuse: 65 is invalid (valid is 1 to 64)
SPRITE CLOSE 65
