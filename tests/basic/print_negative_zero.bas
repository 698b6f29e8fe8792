x = -0.0
PRINT x; 0 * -1
