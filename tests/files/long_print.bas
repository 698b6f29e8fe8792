' LONGSTRING PRINT #n, ls() [;] writes the long string's bytes to a file,
' then CR LF unless a ';' ends the command; #0 is the console; the file
' number is checked at the first byte written, as the firmware's MMfputc
DIM a%(10), e%(2)
LONGSTRING APPEND a%(), "Hello"
OPEN "l.txt" FOR OUTPUT AS #1
LONGSTRING PRINT #1, a%()
LONGSTRING PRINT #1, a%();
LONGSTRING PRINT 1, a%()
CLOSE #1
OPEN "l.txt" FOR INPUT AS #1
PRINT LOF(#1)
LINE INPUT #1, l$
PRINT "["; l$; "]"
LINE INPUT #1, l$
PRINT "["; l$; "]"; EOF(#1)
CLOSE #1
LONGSTRING PRINT #0, a%()
LONGSTRING PRINT #0, a%();
PRINT "|"
ON ERROR SKIP
LONGSTRING PRINT #2, a%()
PRINT MM.ERRMSG$
ON ERROR SKIP
LONGSTRING PRINT #11, a%()
PRINT MM.ERRMSG$
ON ERROR SKIP
LONGSTRING PRINT #-1, a%()
PRINT MM.ERRMSG$
' nothing to write: no byte, no check
LONGSTRING PRINT #2, e%();
PRINT "empty ok"
LONGSTRING PRINT #1, a%(), 3
