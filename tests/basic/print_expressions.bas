a = 3
PRINT "a="; a; " a*2="; a * 2; " str:"; STR$(a)
