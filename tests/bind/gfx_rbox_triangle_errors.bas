' RBOX, TRIANGLE and PIXEL with arrays: the firmware's argument checks.
' Each line's error is caught and printed; the messages are the firmware's
' (Draw.c getint ranges, error 26 for array elements).
MODE 2
ON ERROR SKIP
RBOX 0, 0, 10, 10, 101
PRINT MM.ERRMSG$
ON ERROR SKIP
RBOX 0, 0, 10, 10, -1
PRINT MM.ERRMSG$
ON ERROR SKIP
RBOX 0, 0, 10, 10, 5, &H1000000
PRINT MM.ERRMSG$
ON ERROR SKIP
RBOX 0, 0, 10, 10, 5, 0, -2
PRINT MM.ERRMSG$
ON ERROR SKIP
RBOX 0, 0, 10
PRINT MM.ERRMSG$
ON ERROR SKIP
TRIANGLE 0, 0, 10, 10, 20
PRINT MM.ERRMSG$
ON ERROR SKIP
TRIANGLE 0, 0, 10, 10, 20, 0, -1
PRINT MM.ERRMSG$
ON ERROR SKIP
TRIANGLE 0, 0, 10, 10, 20, 0, 0, -2
PRINT MM.ERRMSG$
DIM x(2) = (201, 202, 203), y(2) = (201, 202, 203), c(2) = (0, &H1000000, 0)
ON ERROR SKIP
PIXEL x(), y(), c()
PRINT MM.ERRMSG$
' nothing was drawn by the refused array (away from the printed lines)
PRINT PIXEL(201, 201); PIXEL(202, 202)
' huge and far-off shapes finish at once
RBOX -1e9, -1e9, 2e9, 2e9, 100, RGB(RED)
TRIANGLE -1e9, -1e9, 1e9, -1e9, 0, 1e9, RGB(RED), RGB(GREEN)
PRINT PIXEL(160, 120) = RGB(GREEN)
