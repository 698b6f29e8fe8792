SUB s(BYREF x)
  x = 1
END SUB
s 1 + 2
