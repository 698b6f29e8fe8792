' sprite misuse: 16 is invalid (valid is 0 to 15)
SPRITE SET TRANSPARENT 16
