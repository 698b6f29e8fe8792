' RAY MINIMAP x outside the screen
MODE 2
DIM INTEGER m%(3)
RAY MAP 2, 2, m%()
RAY MINIMAP 320, 0, 16
