FOR a = 1 TO 2
FOR b = 3 TO 1
PRINT "never"
NEXT b, a
PRINT a; b
