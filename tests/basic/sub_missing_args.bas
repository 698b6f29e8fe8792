SUB s(a, b$, c)
  PRINT a; "["; b$; "]"; c
END SUB
s 1
s 1, , 3
