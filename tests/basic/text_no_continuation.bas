PRINT "one" ' comment _
PRINT "two"
