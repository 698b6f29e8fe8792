' a string map row shorter than w (row 0-based)
DIM m$(1)
m$(0) = "1111"
m$(1) = "101"
RAY MAP 4, 2, m$()
