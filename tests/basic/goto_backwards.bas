n = 0
again: n = n + 1
IF n < 5 THEN GOTO again
PRINT n
