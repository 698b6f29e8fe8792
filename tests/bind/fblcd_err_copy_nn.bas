' FRAMEBUFFER on an LCD panel: Source buffer not created
FRAMEBUFFER COPY N, N
