PRINT -2^2; 2^3^2; 2 + 3 * 4; (2 + 3) * 4
PRINT 1 OR 0 AND 0
PRINT 5 = 5 < 3
PRINT NOT 0 = 1
PRINT 1 + 2 << 1; 2 < 3 = 1
