DIM b(1,1,1,1,1)
PRINT "five ok"
DIM a(1,1,1,1,1,1)
