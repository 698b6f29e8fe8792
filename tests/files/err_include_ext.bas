' #INCLUDE takes .inc files only
#INCLUDE "other.bas"
PRINT "not run"
