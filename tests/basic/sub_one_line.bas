' a SUB or FUNCTION defined on one line: SUB f(x): ... : END SUB
SUB hello(n): PRINT "hello"; n : END SUB
FUNCTION twice(x) : twice = 2 * x : END FUNCTION
SUB none : END SUB
hello 3
PRINT twice(21)
none
PRINT "end"
