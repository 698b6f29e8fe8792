' a ninth active door slot
DIM INTEGER m%(9)
FOR i = 0 TO 9: m%(i) = 16: NEXT i
RAY MAP 10, 1, m%()
FOR i = 0 TO 8
  RAY DOOR i, 0, 0.5
  PRINT i;
NEXT i
