x = 5
IF x > 3 THEN PRINT "big"
IF x < 3 THEN PRINT "small"
IF x = 5 THEN PRINT "a": PRINT "b"
IF x = 4 THEN PRINT "c": PRINT "d"
PRINT "end"
