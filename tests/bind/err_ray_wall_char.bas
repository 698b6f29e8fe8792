' a one-character wall type that is no map character
DIM INTEGER m%(3)
RAY MAP 2, 2, m%()
RAY CELL 1, 1, "W"
