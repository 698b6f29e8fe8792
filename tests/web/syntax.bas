' tests/web/syntax.bas - a statement that does not parse
PRINT "before"
FOR i = 1 TO
PRINT "never"
