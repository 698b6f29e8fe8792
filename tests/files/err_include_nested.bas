' an include inside an include
#INCLUDE "a"
PRINT "not run"
