FOR i = 1 TO 2
  DIM t%
NEXT
