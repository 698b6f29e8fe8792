' framebuffer misuse: Layer 2 not created
FRAMEBUFFER WRITE T
