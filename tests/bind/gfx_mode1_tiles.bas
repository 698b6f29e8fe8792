' MODE 1's colour tiles, as the firmware keeps them: a set pixel shows its
' 8 x 12 tile's foreground, a clear one its background. Drawing in colour
' only sets pixels; CLS, TILE and text on tile boundaries colour tiles.
' PIXEL() reads the tile's colour. Results are printed at the end, since
' PRINT draws (and colours tiles) too.
MODE 1
DIM r$
' white on black after MODE 1: a red circle shows white
CIRCLE 100, 100, 10, 1, 1, RGB(RED)
r$ = HEX$(PIXEL(110, 100)) + " " + HEX$(PIXEL(100, 100))
' CLS gives every tile the COLOUR foreground and the CLS background
COLOUR RGB(RED), RGB(BLUE)
CLS
CIRCLE 100, 100, 10, 1, 1, RGB(GREEN)
r$ = r$ + " " + HEX$(PIXEL(110, 100)) + " " + HEX$(PIXEL(100, 100))
' TILE x, y, fc, bc, w, h: tiles (0, 0) and (1, 0); tile (2, 0) keeps blue
TILE 0, 0, RGB(YELLOW), RGB(GREEN), 2, 1
r$ = r$ + " " + HEX$(PIXEL(0, 0)) + " " + HEX$(PIXEL(8, 5)) + " " + HEX$(PIXEL(16, 0))
' text whose box is on tile boundaries (160 = 20 * 8, 120 = 10 * 12)
' colours its tile; the cell's top-left pixel is background
TEXT 160, 120, "A", "LT", 1, 1, RGB(CYAN), RGB(MAGENTA)
r$ = r$ + " " + HEX$(PIXEL(160, 120))
' off the boundaries it does not: tile (20, 12) keeps red on blue
TEXT 163, 150, "A", "LT", 1, 1, RGB(CYAN), RGB(MAGENTA)
r$ = r$ + " " + HEX$(PIXEL(163, 150))
' any colour but 0 sets a pixel, even &H000001 (black in RGB121)
PIXEL 300, 200, 1
r$ = r$ + " " + HEX$(PIXEL(300, 200))
' TILE HEIGHT clears the screen: tiles of the COLOUR foreground on black
TILE HEIGHT 24
r$ = r$ + " " + HEX$(PIXEL(0, 0)) + " " + HEX$(PIXEL(300, 200))
PIXEL 0, 0, RGB(WHITE)
r$ = r$ + " " + HEX$(PIXEL(0, 0))
MODE 2
ON ERROR SKIP
TILE 0, 0, RGB(RED)
PRINT MM.ERRMSG$
PRINT r$
