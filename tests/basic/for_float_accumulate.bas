FOR x = 0 TO 1 STEP 0.1: n = n + 1: NEXT
PRINT n
