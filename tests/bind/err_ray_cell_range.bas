' RAY CELL x outside the map
DIM INTEGER m%(3)
RAY MAP 2, 2, m%()
RAY CELL 2, 0, 1
