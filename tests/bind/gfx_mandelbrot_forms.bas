' MANDELBROT's forms. Hand-worked values (MODE 2, 320 x 240): the scale
' is int(max(3.5/320, 3/240) * 2^24) = 209715 units a pixel, so pixel
' (0, 0) is c = (-0.5 - 160 * s, -120 * s) ~ (-2.5, -1.5): |c|^2 > 4
' after one iteration, colour 1 of the cycle, COBALT &H0040FF; the centre
' (160, 120) is c = -0.5, inside the set: BLACK.
MODE 2
MANDELBROT DRAW
PRINT HEX$(PIXEL(0, 0)), PIXEL(160, 120)
CLS
MANDELBROT 3
' maxiter 3: the centre runs out of iterations (black), (0, 0) unchanged
PRINT HEX$(PIXEL(0, 0)), PIXEL(160, 120)
' CENTER on the corner: the new centre is (-2.5, -1.5), outside the set
MANDELBROT CENTER 0, 0
PRINT HEX$(PIXEL(160, 120))
MANDELBROT RESET
PRINT HEX$(PIXEL(160, 120))
MANDELBROT
PRINT PIXEL(160, 120)
' PAN by 160 pixels right: the centre becomes -0.5 + 160 * s ~ 1.5: the
' test before iteration 1 passes (z = 0), before 2 too (|c|^2 = 2.25),
' before 3 not (|c^2 + c|^2 ~ 14 > 4): colour 2, CERULEAN &H0080FF
MANDELBROT PAN 160, 0
PRINT HEX$(PIXEL(160, 120))
' ZOOM keeps the centre
MANDELBROT ZOOM 2
PRINT HEX$(PIXEL(160, 120))
