' END cmd$ runs cmd$ as though typed at the prompt once the program ends
' (with the program's variables); a SUB MM.END runs instead of it
x = 5
PRINT "prog"
END "PRINT x * 2"
PRINT "not reached"
