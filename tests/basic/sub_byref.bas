SUB inc2(v)
  v = v + 2
END SUB
a = 1
inc2 a
PRINT a
inc2 a + 0
PRINT a
DIM INTEGER k = 1
inc2 k
PRINT k
DIM arr(3)
inc2 arr(2)
PRINT arr(2)
