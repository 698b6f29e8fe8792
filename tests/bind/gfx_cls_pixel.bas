' CLS, PIXEL and PIXEL(): 24-bit colours reduced to RGB121 by the
' firmware's bit extraction (CLS 15 is black), read back as the nominal
' palette value; c = -1 only moves the graphics position
MODE 2
CLS RGB(WHITE)
PRINT HEX$(PIXEL(0, 0)); " "; HEX$(PIXEL(319, 239))
CLS 15
PRINT HEX$(PIXEL(5, 5))
PIXEL 10, 10, RGB(0, 100, 0)
PIXEL 11, 10, RGB(200, 100, 50)
PIXEL 12, 10, RGB(127, 127, 127)
PIXEL 13, 10, &HFF8000
PRINT HEX$(PIXEL(10, 10)); " "; HEX$(PIXEL(11, 10)); " "; HEX$(PIXEL(12, 10)); " "; HEX$(PIXEL(13, 10))
COLOUR RGB(CYAN)
PIXEL 20.4, 20.6
PIXEL 30, 30, -1
PRINT HEX$(PIXEL(20, 21)); " "; HEX$(PIXEL(30, 30))
' off-screen drawing is clipped silently
PIXEL -5, 1000, RGB(RED)
COLOUR RGB(YELLOW), RGB(BLUE)
CLS
PRINT HEX$(PIXEL(100, 100))
