' FRAMEBUFFER on an LCD panel: Destination buffer not created
FRAMEBUFFER COPY N, L
