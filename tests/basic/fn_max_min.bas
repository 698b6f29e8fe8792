PRINT MAX(1, 5, 3); MIN(4, -2, 7); MAX(2); MIN(-1E39, 0)
x = MAX(1, 2)
PRINT x / 4
