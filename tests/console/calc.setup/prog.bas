PRINT "ran prog"
