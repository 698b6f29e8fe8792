n% = 1
PRINT n%
PRINT n
