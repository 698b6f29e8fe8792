' #INCLUDE: ".INC" added when the name has none (found without case on B:),
' the file's SUBs and FUNCTIONs become the program's; #DEFINE replaces text
' outside strings; #COMMENT START/END and MMDEBUG lines are left out
#INCLUDE "lib/util"
#DEFINE "LIMIT", "3"
hello "world"
FOR i = 1 TO LIMIT
  PRINT twice(i);
NEXT
PRINT
PRINT "LIMIT"
#COMMENT START
PRINT "not this"
#COMMENT END
MMDEBUG PRINT "nor this"
IF 2 =< 3 THEN PRINT "=< is <="
