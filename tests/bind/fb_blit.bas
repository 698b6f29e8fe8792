' BLIT FRAMEBUFFER from, to, xin, yin, xout, yout, w, h [, colour]: a w x h
' copy between buffers, skipping source pixels of the optional palette
' index (RGB(BLACK) is 0).
' Results are printed at the end, since PRINT draws on N too.
MODE 2
FRAMEBUFFER CREATE
FRAMEBUFFER WRITE F
CLS RGB(RED)
PIXEL 1, 1, RGB(BLACK)
FRAMEBUFFER WRITE N
CLS RGB(BLUE)
BLIT FRAMEBUFFER F, N, 0, 0, 10, 10, 3, 3
DIM r$
r$ = HEX$(PIXEL(10, 10)) + " " + HEX$(PIXEL(11, 11)) + " " + HEX$(PIXEL(13, 13))
BLIT FRAMEBUFFER F, N, 0, 0, 20, 20, 3, 3, RGB(BLACK)
r$ = r$ + " " + HEX$(PIXEL(20, 20)) + " " + HEX$(PIXEL(21, 21))
' within one buffer (the bare BLIT), overlapping, and clipped at the edge
BLIT 10, 10, 11, 11, 3, 3
BLIT 0, 0, 318, 238, 10, 10
r$ = r$ + " " + HEX$(PIXEL(12, 12)) + " " + HEX$(PIXEL(319, 239))
PRINT r$
