' framebuffer misuse: Invalid syntax
FRAMEBUFFER MERGE
