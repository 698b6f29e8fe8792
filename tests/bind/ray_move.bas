' RAY MOVE: forward and strafe, the 0.25 collision box, sliding along a
' wall, and a long move that stops at the wall instead of passing it
DIM INTEGER m%(24)
m%() = 1,1,1,1,1, 1,0,0,0,1, 1,0,0,0,1, 1,0,0,0,1, 1,1,1,1,1
RAY MAP 5, 5, m%()
RAY CAMERA 1.5, 1.5, 0
RAY MOVE 1
PRINT RAY(CAMX); RAY(CAMY)
RAY MOVE 0, 1
PRINT RAY(CAMX); RAY(CAMY)
RAY MOVE 100
PRINT RAY(CAMX); RAY(CAMY)
RAY MOVE -0.5
PRINT RAY(CAMX); RAY(CAMY)
' heading 45 into the corner: slides along the east wall
RAY CAMERA 3.5, 2.5, 45
RAY MOVE 1
PRINT RAY(CAMX); RAY(CAMY)
