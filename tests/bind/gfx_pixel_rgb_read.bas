' PIXEL() and RGB() as the firmware 6.03 reads them (Draw.c fun_pixel,
' fun_rgb; RGB121.c ReadBuffer16). PIXEL(x, y) off the screen reads the
' nearest edge pixel: ReadBuffer clamps both coordinates onto the screen.
MODE 2
CLS RGB(BLUE)
PIXEL 0, 10, RGB(RED)
PIXEL 319, 239, RGB(GREEN)
PIXEL 0, 0, RGB(YELLOW)
PRINT HEX$(PIXEL(-5, 10)); " "; HEX$(PIXEL(1E6, 1E6)); " "; HEX$(PIXEL(-1, -1))
PRINT HEX$(PIXEL(0, 10.4)); " "; HEX$(PIXEL(5, 10))
' the read value is the palette colour of the stored RGB121 index, not
' the colour drawn: &H7F7F7F keeps bit 23 clear, bits 15-14 = 01, bit 7
' clear -> index 2, MYRTLE &H004000
PIXEL 1, 1, &H7F7F7F
PRINT HEX$(PIXEL(1, 1))
' RGB(r, g, b): r * 65536 + g * 256 + b, each 0..255
PRINT HEX$(RGB(1, 2, 3)); " "; RGB(255, 255, 255); " "; RGB(0, 0, 0)
' every colour name of Draw.h, any case
PRINT HEX$(RGB(white)); " "; HEX$(RGB(Gray)); " "; HEX$(RGB(GREY)); " "; HEX$(RGB(lightgray))
PRINT HEX$(RGB(LIGHTGREY)); " "; HEX$(RGB(ORANGE)); " "; HEX$(RGB(PINK)); " "; HEX$(RGB(GOLD))
PRINT HEX$(RGB(SALMON)); " "; HEX$(RGB(BEIGE)); " "; HEX$(RGB(MYRTLE)); " "; HEX$(RGB(COBALT))
PRINT HEX$(RGB(MIDGREEN)); " "; HEX$(RGB(CERULEAN)); " "; HEX$(RGB(RUST)); " "; HEX$(RGB(FUCHSIA))
PRINT HEX$(RGB(BROWN)); " "; HEX$(RGB(LILAC)); " "; RGB(BLACK)
' the argument checks: two or four values are the firmware's Invalid syntax
ON ERROR SKIP
PRINT RGB(1, 2)
PRINT MM.ERRMSG$
ON ERROR SKIP
PRINT RGB(1, 2, 3, 4)
PRINT MM.ERRMSG$
ON ERROR SKIP
PRINT RGB(256, 0, 0)
PRINT MM.ERRMSG$
ON ERROR SKIP
PRINT RGB(0, -1, 0)
PRINT MM.ERRMSG$
ON ERROR SKIP
PRINT RGB(PURPLE)
PRINT MM.ERRMSG$
ON ERROR SKIP
PRINT PIXEL(1)
PRINT MM.ERRMSG$
