PRINT "a"
~ = 1
