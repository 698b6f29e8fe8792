' REFRESH on an LCD edition: the colour panel already shows every
' drawing (the firmware's Display_Refresh returns at once there).
' PIXEL() reads the RGB565 panel: red &HFF0000 is stored as &HF800
' and read back as &HF80000.
PIXEL 1, 1, RGB(RED)
REFRESH
PRINT HEX$(PIXEL(1, 1))
