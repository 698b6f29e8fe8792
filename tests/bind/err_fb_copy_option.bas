' framebuffer misuse: Invalid syntax
FRAMEBUFFER CREATE
FRAMEBUFFER COPY F, N, C
