FOR i = 1 TO 2
NEXT j
