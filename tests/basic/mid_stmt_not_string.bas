x = 1
MID$(x, 1) = "a"
