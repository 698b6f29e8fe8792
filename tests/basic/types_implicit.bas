PRINT q; r$; "|"
q = q + 1
PRINT q
