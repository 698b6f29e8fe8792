' PRINT @(x [, y] [, m]) (manual: PRINT; the firmware's fun_at and
' GUIPrintChar): m 0 normal, 1 no background, 2 inverted, 5 the text in
' the background colour with no background; 3, 4, 6, 7 as 0; above 7
' "Number out of bounds". y omitted keeps the row; @() may come anywhere
' in the PRINT; the mode ends with the PRINT; no line wrap after @.
' A space's cell is all background, so it shows the background rule
' whatever the font's glyphs look like; for the text colour one set and
' one clear pixel of "A" are found first. Results are printed at the end.
MODE 2
CLS RGB(GREEN)
COLOUR RGB(RED), RGB(BLUE)
DIM r$, fx, fy, cx, cy, x, y
PRINT @(10, 10) " ";
r$ = HEX$(PIXEL(12, 12))
PRINT @(30, 10, 1) " ";
r$ = r$ + " " + HEX$(PIXEL(32, 12))
PRINT @(50, 10, 2) " ";
r$ = r$ + " " + HEX$(PIXEL(52, 12))
PRINT @(70, 10, 5) " ";
r$ = r$ + " " + HEX$(PIXEL(72, 12))
PRINT @(90, 10, 7) " ";
r$ = r$ + " " + HEX$(PIXEL(92, 12))
' a set (red) and a clear (blue) pixel of "A" in mode 0
PRINT @(110, 10) "A";
fx = -1 : cx = -1
FOR y = 0 TO 7
  FOR x = 0 TO 5
    IF PIXEL(110 + x, 10 + y) = RGB(RED) THEN fx = x : fy = y
    IF PIXEL(110 + x, 10 + y) = RGB(BLUE) THEN cx = x : cy = y
  NEXT
NEXT
' mode 5: the set pixel in the background colour, the clear one untouched
PRINT @(130, 10, 5) "A";
r$ = r$ + " " + HEX$(PIXEL(130 + fx, 10 + fy)) + " " + HEX$(PIXEL(130 + cx, 10 + cy))
' mode 2: the set pixel in the background colour, the clear one in the text colour
PRINT @(150, 10, 2) "A";
r$ = r$ + " " + HEX$(PIXEL(150 + fx, 10 + fy)) + " " + HEX$(PIXEL(150 + cx, 10 + cy))
' @(x) keeps the row
PRINT @(0, 50) " ";
PRINT @(200) " ";
r$ = r$ + " " + HEX$(PIXEL(202, 52))
' @() in the middle of the PRINT
PRINT @(0, 70) "" @(250, 90, 2) " ";
r$ = r$ + " " + HEX$(PIXEL(252, 92))
' the mode ends with the PRINT
PRINT @(260, 100, 1) " ";
PRINT " ";
r$ = r$ + " " + HEX$(PIXEL(268, 102))
' no wrap after @: the second cell is clipped at the right edge
PRINT @(312, 120) "  ";
r$ = r$ + " " + HEX$(PIXEL(1, 130))
' without @ the same text wraps to the next line
PRINT @(312, 160) " ";
PRINT " ";
r$ = r$ + " " + HEX$(PIXEL(1, 170))
ON ERROR SKIP 1
PRINT @(0, 0, 8) "x"
r$ = r$ + " " + MM.ERRMSG$
ON ERROR SKIP 1
PRINT @(0, 0, -1) "x"
r$ = r$ + " / " + MM.ERRMSG$
PRINT @(0, 200) r$
