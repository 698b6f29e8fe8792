' framebuffer misuse: Invalid syntax
FRAMEBUFFER CLOSE N
