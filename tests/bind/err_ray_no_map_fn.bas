' RAY(MAPW) without a map
RAY DEFINE 1, 2, 3, 4
PRINT RAY(MAPW)
