PRINT "aéb"
