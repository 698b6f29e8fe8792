' framebuffer misuse: Framebuffer already exists
FRAMEBUFFER LAYER
FRAMEBUFFER LAYER 4
