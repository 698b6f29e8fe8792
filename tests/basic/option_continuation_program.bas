' OPTION CONTINUATION LINES ON written in the program: its lines are read
' joined, as on a device that has the option set
OPTION CONTINUATION LINES ON
PRINT "one"; _
 " two"
a = 1 + _
    2
PRINT a
