' RAY(WALL col) beyond the rendered width
MODE 2
DIM INTEGER m%(3)
RAY MAP 2, 2, m%()
RAY RENDER
PRINT RAY(WALL 320)
