PRINT "a" * "b"
