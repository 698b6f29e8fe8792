' MODE 1 is 1 bit a pixel: any colour with a non-zero RGB121 index sets a
' pixel, which reads back as white
PIXEL 1, 1, RGB(RED)
PIXEL 2, 1, RGB(BLACK)
PIXEL 3, 1, 5
PRINT HEX$(PIXEL(1, 1)); " "; HEX$(PIXEL(2, 1)); " "; HEX$(PIXEL(3, 1))
