DIM INTEGER v(3)
SUB fillin(x%())
  LOCAL i%
  FOR i% = 0 TO BOUND(x%())
    x%(i%) = i% * i%
  NEXT
END SUB
fillin v()
PRINT v(0); v(1); v(2); v(3)
