PRINT "a" + 1
