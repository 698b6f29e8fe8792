PRINT 1
/* opened here
PRINT 2
comment */
PRINT 3
