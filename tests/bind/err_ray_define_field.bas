' RAY(DEFINE t, p) with p outside 0..3
RAY CAMERA 1, 1, 0
PRINT RAY(DEFINE 1, 4)
