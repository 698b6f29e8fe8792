' RAY DOOR on a wall type without the door flag
DIM INTEGER m%(3)
m%(3) = 5
RAY MAP 2, 2, m%()
RAY DOOR 1, 1, 0.5
