' RAY MAP with an INTEGER array: size, cells row by row, the wall defaults
' it sets, and a second RAY MAP replacing the map
DIM INTEGER m%(11)
m%() = 1,2,3, 0,0,4, 31,0,5, 6,7,8
RAY MAP 3, 4, m%()
PRINT RAY(MAPW); RAY(MAPH)
PRINT RAY(CELL 0, 0); RAY(CELL 2, 1); RAY(CELL 0, 2); RAY(CELL 1, 2); RAY(CELL 2, 3)
PRINT RAY(DEFINE 1, 0); RAY(DEFINE 1, 1); RAY(DEFINE 1, 2); RAY(DEFINE 1, 3)
PRINT RAY(DEFINE 16, 0); RAY(DEFINE 16, 1); RAY(DEFINE 16, 2); RAY(DEFINE 16, 3)
DIM INTEGER big%(99)
big%(99) = 9
RAY MAP 1, 1, big%()
PRINT RAY(MAPW); RAY(MAPH); RAY(CELL 0, 0)
