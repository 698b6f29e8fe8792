' INPUT with nothing left to read ends the run as END does (exit 0) with
' one line on stderr, never waiting
PRINT "start"
INPUT a
PRINT "not reached"
