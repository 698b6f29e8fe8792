' a string map with fewer than h rows
DIM m$(3)
RAY MAP 2, 5, m$()
