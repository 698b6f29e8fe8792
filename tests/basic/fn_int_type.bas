a = INT(2.7) / 2
PRINT a; CINT(1E300 > 1)
