' an unknown RAY() keyword
RAY CAMERA 1, 1, 0
PRINT RAY(HEIGHT)
