PRINT 1
/* this is a
PRINT 2
block comment */ PRINT 5
*/
PRINT 3
