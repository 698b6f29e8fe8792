PRINT 1; 2; -3
PRINT "a", "b"
PRINT "no newline";
PRINT " then"
PRINT 1.5, -2.5
PRINT
PRINT "x" "y"
PRINT "trail",
PRINT "z"
