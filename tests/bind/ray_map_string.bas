' RAY MAP with a STRING array: one row per element, 0-9 A-V a-v as wall
' types; extra characters and rows are ignored
DIM m$(3) LENGTH 8
m$(0) = "1A2v9"
m$(1) = "0000000"
m$(2) = "V0b0cX"
RAY MAP 5, 3, m$()
PRINT RAY(MAPW); RAY(MAPH)
PRINT RAY(CELL 0, 0); RAY(CELL 1, 0); RAY(CELL 2, 0); RAY(CELL 3, 0); RAY(CELL 4, 0)
PRINT RAY(CELL 0, 2); RAY(CELL 2, 2); RAY(CELL 4, 2); RAY(CELL 3, 1)
