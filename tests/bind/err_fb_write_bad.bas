' framebuffer misuse: Invalid syntax
FRAMEBUFFER WRITE X
