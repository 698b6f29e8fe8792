' FRAMEBUFFER on an LCD panel: Layer buffer not created
FRAMEBUFFER WRITE L
