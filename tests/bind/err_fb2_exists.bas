' framebuffer misuse: Framebuffer 2 already exists
FRAMEBUFFER CREATE 2
FRAMEBUFFER CREATE 2
