' MATH SENSORFUSION MADGWICK / MAHONY: one orientation kept between calls,
' dt = the whole ms since the previous call (PAUSE sets it here), the
' magnetometer optional; expected values from tests/basic/oracle/sensorfusion.py
' (an independent model: finite-difference gradient, quaternion products)
p = 99 : r = 99 : y = 99
PAUSE 100
MATH SENSORFUSION MADGWICK 0, 0, 1, 0, 0, 0.5, , , , p, r, y
GOSUB show
PAUSE 100
MATH SENSORFUSION MADGWICK 0.1, 0.2, 0.97, 0.3, -0.2, 0.5, , , , p, r, y
GOSUB show
PAUSE 50
MATH SENSORFUSION MADGWICK 0.1, 0.2, 0.97, 0.3, -0.2, 0.5, , , , p, r, y, 0.1
GOSUB show
PAUSE 200
MATH SENSORFUSION MADGWICK 0.05, -0.1, 1.02, 0.1, 0, -0.4, 21000, -3000, 42000, p, r, y
GOSUB show
PAUSE 20
MATH SENSORFUSION MADGWICK 0.05, -0.1, 1.02, 0.1, 0, -0.4, 21000, -3000, 42000, p, r, y, 0.05
GOSUB show
PAUSE 100
MATH SENSORFUSION MAHONY 0.1, 0.2, 0.97, 0.3, -0.2, 0.5, , , , p, r, y
GOSUB show
PAUSE 100
MATH SENSORFUSION MAHONY 0.1, 0.2, 0.97, 0.3, -0.2, 0.5, , , , p, r, y, 2
GOSUB show
PAUSE 30
MATH SENSORFUSION MAHONY 0.05, -0.1, 1.02, 0.1, 0, -0.4, 21000, -3000, 42000, p, r, y, 5, 0.5
GOSUB show
PAUSE 30
MATH SENSORFUSION MAHONY 0.05, -0.1, 1.02, 0.1, 0, -0.4, 21000, -3000, 42000, p, r, y, 5, 0.5
GOSUB show
' no acceleration: nothing changes (the time step is used up)
PAUSE 2500
MATH SENSORFUSION MAHONY 0, 0, 0, 1, 1, 1, , , , p, r, y
GOSUB show
' OPTION ANGLE DEGREES: the gyro in degrees a second, the angles in degrees
OPTION ANGLE DEGREES
PAUSE 40
MATH SENSORFUSION MAHONY 0.2, 0, 0.9, 20, -10, 5, , , , p, r, y, 1
GOSUB show
DIM INTEGER k
ON ERROR SKIP : MATH SENSORFUSION KALMAN 0, 0, 1, 0, 0, 0, , , , p, r, y
PRINT MM.ERRMSG$
ON ERROR SKIP : MATH SENSORFUSION MAHONY 0, 0, 1, 0, 0, 0, , , , p, r
PRINT MM.ERRMSG$
ON ERROR SKIP : MATH SENSORFUSION MADGWICK 0, 0, 1, 0, 0, 0, , , , p, r, y, 1, 2
PRINT MM.ERRMSG$
ON ERROR SKIP : MATH SENSORFUSION MAHONY 0, 0, 1, 0, 0, 0, , , , p, r, k
PRINT MM.ERRMSG$
END
show:
PRINT FORMAT$(p, "%.6f"); " "; FORMAT$(r, "%.6f"); " "; FORMAT$(y, "%.6f")
RETURN
