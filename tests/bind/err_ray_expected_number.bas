' a string where RAY CAMERA wants a number
RAY CAMERA "a", 1, 0
