' map width outside 1..256
DIM INTEGER m%(9)
RAY MAP 257, 1, m%()
