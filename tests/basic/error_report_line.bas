x = 1
PRINT "a": y = 1 / 0: PRINT "b"
