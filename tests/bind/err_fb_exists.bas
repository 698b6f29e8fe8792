' framebuffer misuse: Framebuffer already exists
FRAMEBUFFER CREATE
FRAMEBUFFER CREATE
