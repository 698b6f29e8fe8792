CONST K = 1
SUB s(x)
  x = 2
END SUB
s K
PRINT K
