' RAY CELL writes a map cell (a number or one map character); RAY(CELL)
' reads it back; a float coordinate rounds half away from zero
DIM INTEGER m%(15)
RAY MAP 4, 4, m%()
RAY CELL 1, 2, 7
RAY CELL 3, 3, "V"
RAY CELL 0, 0, "b"
RAY CELL 2.5, 0.4, 9
PRINT RAY(CELL 1, 2); RAY(CELL 3, 3); RAY(CELL 0, 0); RAY(CELL 3, 0)
RAY CELL 1, 2, 0
PRINT RAY(CELL 1, 2)
