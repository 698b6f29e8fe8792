' framebuffer misuse: Frame buffer not created
FRAMEBUFFER WRITE F
