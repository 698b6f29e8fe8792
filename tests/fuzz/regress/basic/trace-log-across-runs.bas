' TRACE ON prints [line] as each line is entered (not again for a jump into
' the middle of a line), waiting 1 ms a line; TRACE LIST n the last n lines
PRINT "start"
TRACE ON
PRINT "a"
' comment
FOR i = 1 TO 2
  PRIN: TRACE LIST 128 : PRINT MM.ERRMSG$
ON ERROR SKIP : TRACE FOO : PRINT MM.ERRMSG$
