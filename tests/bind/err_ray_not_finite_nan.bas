' a NaN door offset (INF - INF)
DIM INTEGER m%(3)
m%(0) = 16
RAY MAP 2, 2, m%()
RAY DOOR 0, 0, EXP(1000) - EXP(1000)
