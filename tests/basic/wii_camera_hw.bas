' WII CLASSIC and WII NUNCHUCK (the firmware's two-word tokens) and
' CAMERA need hardware a desktop has not: each gives one clear error
' naming itself. CAMERA is a word of the HDMI build (this test runs with
' --edition hdmi); DEVICE(WII ...) reads a controller never opened.
OPTION CONSOLE SERIAL
ON ERROR SKIP : WII CLASSIC OPEN : PRINT MM.ERRMSG$
ON ERROR SKIP : WII NUNCHUCK OPEN : PRINT MM.ERRMSG$
ON ERROR SKIP : WII NUNCHUCK CLOSE : PRINT MM.ERRMSG$
ON ERROR SKIP : WII OPEN : PRINT MM.ERRMSG$
ON ERROR SKIP : CAMERA OPEN 1, 2, 3, 4, 5, 6, 7 : PRINT MM.ERRMSG$
ON ERROR SKIP : CAMERA CAPTURE : PRINT MM.ERRMSG$
ON ERROR SKIP : x = DEVICE(WII LX) : PRINT MM.ERRMSG$
ON ERROR SKIP : x = DEVICE(NUNCHUCK AX) : PRINT MM.ERRMSG$
