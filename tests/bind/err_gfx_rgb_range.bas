' a component outside 0..255
PRINT RGB(256, 0, 0)
