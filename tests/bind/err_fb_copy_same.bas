' framebuffer misuse: Buffer not created
FRAMEBUFFER COPY F, N
