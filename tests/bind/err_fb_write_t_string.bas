' framebuffer misuse: Layer Top not created
FRAMEBUFFER WRITE "T"
