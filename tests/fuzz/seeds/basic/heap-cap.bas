DIM big(20000000)
PRINT "unreachable"
