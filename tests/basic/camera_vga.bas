' CAMERA is not a word of the VGA build (the default edition).
CAMERA OPEN 1, 2, 3, 4, 5, 6, 7
