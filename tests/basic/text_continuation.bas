PRINT "one" + _
 "two"
PRINT "three"
