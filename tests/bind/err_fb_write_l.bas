' framebuffer misuse: Layer not created
FRAMEBUFFER WRITE L
