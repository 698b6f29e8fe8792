OPTION CONTINUATION LINES ON
' written in the program, the option joins the lines below (issue 11)
PRINT "a" _
"b"
