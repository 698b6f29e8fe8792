OPTION EXPLICIT
CONST MAP_W = 5
CONST MAP_H = 3
DIM INTEGER x%, y%
DIM k$
DIM INTEGER world%(MAP_W * MAP_H - 1)
RESTORE MapData1
FOR y% = 0 TO MAP_H - 1
  READ k$: k$ = k$ + "1"
  FOR x% = 0 TO MAP_W - 1
    world%(y% * MAP_W + x%) = VAL(MID$(k$, x% + 1, 1))
  NEXT x%
NEXT y%
FOR y% = 0 TO MAP_H - 1
  FOR x% = 0 TO MAP_W - 1
    IF world%(y% * MAP_W + x%) > 0 THEN
      world%(y% * MAP_W + x%) = ((x% + y%) MOD 5) + 1
    ENDIF
  NEXT x%
NEXT y%
FOR y% = 0 TO MAP_H - 1
  FOR x% = 0 TO MAP_W - 1
    PRINT STR$(world%(y% * MAP_W + x%));
  NEXT x%
  PRINT
NEXT y%
MapData1:
DATA 1111
DATA 1001
DATA 1111
