x = 5
PRINT -x; +x; - -x; -(2+3)
