' framebuffer misuse: Frame 2 not created
FRAMEBUFFER WRITE 2
