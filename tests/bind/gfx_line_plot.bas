' LINE PLOT ydata() [, nbr [, xstart [, xinc [, ystart [, yinc [, c]]]]]]:
' points (xstart + i*xinc, ydata(ystart + i*yinc)) joined by 1-pixel lines;
' the firmware stops when the y index passes nbr (its segment count)
MODE 2
CLS
DIM y%(3) = (10, 20, 20, 5)
LINE PLOT y%(), , 5, 10
' (5,10)-(15,20), (15,20)-(25,20), (25,20)-(35,5)
PRINT PIXEL(5, 10) > 0; PIXEL(10, 15) > 0; PIXEL(20, 20) > 0; PIXEL(35, 5) > 0
PRINT PIXEL(36, 5) > 0; PIXEL(20, 21) > 0
' yinc 2: y index 0 then 2, and 2 + 2 reaches nbr 4, so one segment
LINE PLOT y%(), , 100, 10, 0, 2, RGB(RED)
PRINT HEX$(PIXEL(105, 15)); " "; PIXEL(115, 20) > 0
' nbr 2: one segment only
DIM f(2) = (50.9, 60.2, 70)
LINE PLOT f(), 2, 200, 4
PRINT PIXEL(200, 50) > 0; PIXEL(204, 60) > 0; PIXEL(208, 70) > 0
ON ERROR SKIP
LINE PLOT 5
PRINT MM.ERRMSG$
ON ERROR SKIP
LINE PLOT y%(), 1, 0, 0
PRINT MM.ERRMSG$
ON ERROR SKIP
LINE PLOT y%(), , , , 3
PRINT MM.ERRMSG$
ON ERROR SKIP
LINE PLOT y%(), 1, 2, 3, 0, 1, 0, 9
PRINT MM.ERRMSG$
