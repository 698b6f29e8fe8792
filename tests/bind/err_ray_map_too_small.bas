' an integer map array with fewer than w * h elements
DIM INTEGER m%(14)
RAY MAP 4, 4, m%()
