' POS: the console column, 1 at the start of a line; a comma in PRINT
' advances the firmware's tracker to the next 14-column zone (1, 15, 29...),
' which TAB() then counts from
PRINT "abc"; POS
PRINT POS
PRINT "a"; TAB(5); "b"; POS
PRINT "x", POS
PRINT "x",; TAB(20); "y"
PRINT 1, 2, POS
