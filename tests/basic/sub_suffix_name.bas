SUB foo$
END SUB
PRINT "a"
foo
