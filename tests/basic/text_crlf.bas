PRINT "a"
PRINT "b"
