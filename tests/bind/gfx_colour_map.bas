' COLOUR MAP, MAP() and GETSCANLINE (firmware Draw.c cmd_colourmap,
' fun_map, fun_getscanline). Expected values worked by hand from the
' palette (RGB121map: code 8 RED, 15 WHITE, 6 GREEN) and MAP()'s formula
' (bit 3 -> bit 23, bits 2-1 -> 15-14, bit 0 -> 7).
MODE 2
DIM in%(3) = (0, 8, 15, 6), out%(3), o(3), m%(15)
COLOUR MAP in%(), out%()
PRINT HEX$(out%(0)); " "; HEX$(out%(1)); " "; HEX$(out%(2)); " "; HEX$(out%(3))
FOR i = 0 TO 15 : m%(i) = i * 65536 + 1 : NEXT
COLOUR MAP in%(), o(), m%()
PRINT o(0); o(1); o(2); o(3)
PRINT HEX$(MAP(8)); " "; HEX$(MAP(15)); " "; HEX$(MAP(6)); " "; MAP(0)
' the screen's code n is what MAP(n) draws
PIXEL 3, 3, MAP(5)
PRINT HEX$(PIXEL(3, 3))
' GETSCANLINE: 525 lines a 1/60 s frame at 640 x 480, so a PAUSE of 5 ms
' moves it on by 5 / 16.667 * 525 = 157.5 lines (plus a statement or two)
a = GETSCANLINE
PAUSE 5
b = GETSCANLINE
PRINT a >= 0 AND a < 525, (b - a + 525) MOD 525 >= 157 AND (b - a + 525) MOD 525 <= 158
DIM s$(3), in2%(3) = (0, 16, 1, 2), sh%(14)
ON ERROR SKIP
COLOUR MAP in2%(), out%()
PRINT MM.ERRMSG$
ON ERROR SKIP
COLOUR MAP in%(), out%(), sh%()
PRINT MM.ERRMSG$
m%(3) = &H1000000
ON ERROR SKIP
COLOUR MAP in%(), out%(), m%()
PRINT MM.ERRMSG$
ON ERROR SKIP
COLOUR MAP in%(), sh%()
PRINT MM.ERRMSG$
ON ERROR SKIP
COLOUR MAP s$(), out%()
PRINT MM.ERRMSG$
ON ERROR SKIP
COLOUR MAP in%()
PRINT MM.ERRMSG$
ON ERROR SKIP
PRINT MAP(16)
PRINT MM.ERRMSG$
ON ERROR SKIP
PRINT MAP(256)
PRINT MM.ERRMSG$
ON ERROR SKIP
MAP(16) = 0
PRINT MM.ERRMSG$
ON ERROR SKIP
MAP 3
PRINT MM.ERRMSG$
MODE 1
ON ERROR SKIP
PRINT MAP(1)
PRINT MM.ERRMSG$
ON ERROR SKIP
MAP SET
PRINT MM.ERRMSG$
' COLOR has no MAP form (the firmware's token is "Colour Map"): this is
' COLOR with the value of the MAP() function, code 15 (white) on code 0
MODE 2
COLOR Map(15), (0)
PIXEL 5, 5
PRINT HEX$(PIXEL(5, 5))
