' an integer map cell outside 0..31 (value, element)
DIM INTEGER m%(3)
m%(3) = 40
RAY MAP 2, 2, m%()
