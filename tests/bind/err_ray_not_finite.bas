' an infinite coordinate (EXP(1000) is +INF)
RAY CAMERA EXP(1000), 1, 0
