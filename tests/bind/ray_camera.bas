' RAY CAMERA sets position and heading (normalised to 0..360); it opens
' the raycaster without a map; integers and floats both work
RAY CAMERA 2.5, 3.25, 90
PRINT RAY(CAMX); RAY(CAMY); RAY(CAMA)
RAY CAMERA 1, 2, -90, 66
PRINT RAY(CAMX); RAY(CAMY); RAY(CAMA)
RAY CAMERA 0, 0, 725
PRINT RAY(CAMA)
RAY CAMERA 1.5, 1.5, 0, 500
PRINT RAY(CAMA)
' built-in functions inside earlier arguments keep the commas apart
RAY CAMERA ABS(-2), SQR(9), MAX(1, 2)
PRINT RAY(CAMX); RAY(CAMY); RAY(CAMA)
