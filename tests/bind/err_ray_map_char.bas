' a string map character that is not 0-9, A-V, a-v
DIM m$(1)
m$(0) = "10*1"
RAY MAP 4, 1, m$()
