' PIXEL() outside the screen
MODE 2
PRINT PIXEL(320, 0)
