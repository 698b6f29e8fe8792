GoTo MyLabel
PRINT "no"
mylabel: PRINT "yes"
