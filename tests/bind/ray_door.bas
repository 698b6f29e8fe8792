' RAY DOOR: a door slot with an offset (clamped to 0..1), RAY(DOOR) -1
' without a slot, the camera passes only a fully open door, DOOR CLOSE and
' DOOR CLEAR release slots, the cell stays a wall
DIM INTEGER m%(14)
m%() = 1,1,1,1,1, 0,0,16,0,0, 1,1,1,1,1
RAY MAP 5, 3, m%()
RAY CAMERA 0.5, 1.5, 0
PRINT RAY(DOOR 2, 1)
RAY DOOR 2, 1, 0.5
PRINT RAY(DOOR 2, 1)
RAY MOVE 3
PRINT RAY(CAMX)
RAY DOOR 2, 1, 7
PRINT RAY(DOOR 2, 1)
RAY MOVE 3
PRINT RAY(CAMX)
RAY DOOR 2, 1, -1
PRINT RAY(DOOR 2, 1)
RAY DOOR CLOSE 2, 1
PRINT RAY(DOOR 2, 1); RAY(CELL 2, 1)
RAY DOOR CLOSE 2, 1
RAY DOOR 2, 1, 0.25
RAY DOOR CLEAR
PRINT RAY(DOOR 2, 1)
