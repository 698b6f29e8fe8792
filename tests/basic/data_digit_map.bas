DIM k$
DIM INTEGER world%(7)
RESTORE MapData
FOR y% = 0 TO 1
  READ k$
  FOR x% = 0 TO 3
    world%(y% * 4 + x%) = VAL(MID$(k$, x% + 1, 1))
  NEXT x%
NEXT y%
PRINT world%(0); world%(1); world%(5); world%(7)
MapData:
DATA 1011
DATA 0110
