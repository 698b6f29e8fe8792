' MATH SINC: windowed-sinc smoothing (n points) and resampling (m points);
' expected values from an independent python model of the firmware's
' kernel (Hamming window, normalised, end values repeated)
DIM x(9), y(9), xs(9), ys(9), xo(6), yo(6), xi%(9)
FOR i = 0 TO 9 : x(i) = i : READ y(i) : NEXT
DATA 0, 0, 1, 4, 2, 8, 5, 5, 9, 3
MATH SINC x(), y(), 10, 5, 0.2, xs(), ys()
FOR i = 0 TO 9 : PRINT FORMAT$(xs(i), "%.6f"); " "; FORMAT$(ys(i), "%.6f") : NEXT
MATH SINC x(), y(), 10, 7, 6, 0.25, xo(), yo()
FOR i = 0 TO 6 : PRINT FORMAT$(xo(i), "%.6f"); " "; FORMAT$(yo(i), "%.6f") : NEXT
ON ERROR SKIP : MATH SINC x(), y(), 10, 5, 0, xs(), ys() : PRINT MM.ERRMSG$
ON ERROR SKIP : MATH SINC x(), y(), 10, 5, 0.6, xs(), ys() : PRINT MM.ERRMSG$
ON ERROR SKIP : MATH SINC x(), y(), 10, 5, 0.2, xs() : PRINT MM.ERRMSG$
ON ERROR SKIP : MATH SINC x(), y(), 11, 5, 0.2, xs(), ys() : PRINT MM.ERRMSG$
ON ERROR SKIP : MATH SINC x(), y(), 10, 8, 5, 0.2, xo(), yo() : PRINT MM.ERRMSG$
ON ERROR SKIP : MATH SINC xi%(), y(), 10, 5, 0.2, xs(), ys() : PRINT MM.ERRMSG$
ON ERROR SKIP : MATH SINC x(), y(), 10001, 5, 0.2, xs(), ys() : PRINT MM.ERRMSG$
