' OPTION CONSOLE SERIAL | SCREEN | BOTH | NONE: where PRINT goes (stdout is
' the serial console); rest of the line ignored as the firmware does
PRINT "both"
OPTION CONSOLE SCREEN
PRINT "screen only"
OPTION CONSOLE NONE
PRINT "nowhere"
OPTION CONSOLE SERIAL
PRINT "serial"
OPTION CONSOLE BOTH
PRINT "both again"
OPTION CONSOLE SIDEWAYS
