' MATH PID: a controller whose callback runs every T = 0.1 s; expected
' outputs from an independent python model of the manual's controller
' (trapezoidal integral, band-limited derivative on the measurement)
DIM p!(13)
p(0) = 2 : p(1) = 0.5 : p(2) = 0.1 : p(3) = 0.02
p(4) = -10 : p(5) = 10 : p(6) = -5 : p(7) = 5 : p(8) = 0.1
meas = 0 : n = 0
ON ERROR SKIP : MATH PID START 1 : PRINT MM.ERRMSG$
ON ERROR SKIP : x = MATH(PID 1, 1, 0) : PRINT MM.ERRMSG$
MATH PID INIT 1, p(), ctl
ON ERROR SKIP : x = MATH(PID 1, 1, 0) : PRINT MM.ERRMSG$
t0 = TIMER
MATH PID START 1
DO : LOOP UNTIL n >= 5
MATH PID STOP 1
PAUSE 500
PRINT n; " "; FORMAT$(p(9), "%.6f"); " "; FORMAT$(p(13), "%.6f")
DIM q!(12), r%(13)
ON ERROR SKIP : MATH PID INIT 2, q(), ctl : PRINT MM.ERRMSG$
ON ERROR SKIP : MATH PID INIT 2, r%(), ctl : PRINT MM.ERRMSG$
p(8) = 0.0005
ON ERROR SKIP : MATH PID INIT 2, p(), ctl : PRINT MM.ERRMSG$
ON ERROR SKIP : MATH PID INIT 9, p(), ctl : PRINT MM.ERRMSG$
ON ERROR SKIP : MATH PID INIT 2, p() : PRINT MM.ERRMSG$
ON ERROR SKIP : MATH PID GO 2 : PRINT MM.ERRMSG$
ON ERROR SKIP : MATH PID STOP 2 : PRINT MM.ERRMSG$
END
SUB ctl
  LOCAL o = MATH(PID 1, 1.0, meas)
  n = n + 1
  PRINT n; " "; FORMAT$(o, "%.6f"); INT((TIMER - t0) / 10)
  meas = meas + o * 0.1
END SUB
