' CHAIN to a file that is not there
PRINT "a"
CHAIN "nothere.bas"
PRINT "b"
