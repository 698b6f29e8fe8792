PRINT "ab	c"
	PRINT	"x"
