PRINT "ab"; TAB(5); "c"
PRINT "abcdef"; TAB(3); "x"
PRINT TAB(3); "y"
