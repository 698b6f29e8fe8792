' a FLOAT array is neither INTEGER nor STRING
DIM FLOAT m(3)
RAY MAP 2, 2, m()
