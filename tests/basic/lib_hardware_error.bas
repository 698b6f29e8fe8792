PRINT "before"
WS2812 O, GP2, 1, c%
PRINT "after"
