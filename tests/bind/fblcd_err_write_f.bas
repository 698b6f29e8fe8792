' FRAMEBUFFER on an LCD panel: Frame buffer not created
FRAMEBUFFER WRITE "f"
