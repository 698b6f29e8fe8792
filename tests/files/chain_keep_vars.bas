' CHAIN keeps the variables: the second program prints the first's
DIM a%(2) = (10, 20, 30)
x = 1.5
n% = 7
s$ = "kept"
CONST k = 99
OPEN "out.txt" FOR OUTPUT AS #1
PRINT #1, "written"
PRINT "first"
CHAIN "second.bas", "one two"
PRINT "not reached"
