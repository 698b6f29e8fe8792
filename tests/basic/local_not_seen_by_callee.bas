SUB inner
  PRINT v
END SUB
SUB outer
  LOCAL v = 7
  inner
  PRINT v
END SUB
v = 1
outer
