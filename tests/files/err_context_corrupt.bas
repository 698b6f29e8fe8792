' a .vars that SAVE CONTEXT did not write (here cut short): the firmware's
' "Internal error", the program's variables left as they were
x = 4
ON ERROR SKIP
LOAD CONTEXT
PRINT MM.ERRMSG$; x
DRIVE "A:"
OPEN ".vars" FOR OUTPUT AS #1
PRINT #1, "junk"
CLOSE #1
LOAD CONTEXT
