' framebuffer misuse: Invalid syntax
BLIT 0, 0, 10, 10, 5, 5
