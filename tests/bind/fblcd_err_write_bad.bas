' FRAMEBUFFER on an LCD panel: Invalid syntax
FRAMEBUFFER WRITE "T"
