' an error in an included file: the line is counted in the merged program
' as the device counts it (comment-only and empty lines left out, one
' marker line per included file)

PRINT "start"
#INCLUDE "inc/bad.inc"
boom
