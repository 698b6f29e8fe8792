' SPRITE SCROLL keeps every bit of a 16-bit pixel (PicoCalc RGB565): red
' reads back &HF80000 and green &H00FC00 after moving, as before it
CLS
BOX 0, 0, 10, 10, 0, RGB(RED), RGB(RED)
c = PIXEL(5, 5)
SPRITE SCROLL 20, 0
PRINT HEX$(PIXEL(25, 5)); " "; HEX$(c)
SPRITE SCROLL 0, 0, RGB(BLUE)
SPRITE SCROLL -5, 0, RGB(GREEN)
PRINT HEX$(PIXEL(MM.HRES - 2, 5))
