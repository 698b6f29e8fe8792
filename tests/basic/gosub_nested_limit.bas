r:
n = n + 1
GOSUB r
