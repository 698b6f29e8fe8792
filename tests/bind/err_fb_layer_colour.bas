' framebuffer misuse: 16 is invalid (valid is 0 to 15)
FRAMEBUFFER LAYER 16
