' CALL(name$ [, args]) calls the user FUNCTION the string names (any case,
' a type suffix allowed); CALL name$ [, args] the SUB
FUNCTION twice(x)
  twice = 2 * x
END FUNCTION
FUNCTION greet$(a$, n%)
  greet$ = a$ + STR$(n%)
END FUNCTION
SUB show(a, b$)
  PRINT "show"; a; b$
END SUB
f$ = "tw" + "ice"
PRINT CALL(f$, 21)
y = CALL("TWICE", 1.5) + 1
PRINT y
PRINT CALL("greet$", "n", 3)
n$ = "SH" + "ow"
CALL n$, 5, "x"
CALL "show"
ON ERROR SKIP
PRINT CALL("show")
PRINT MM.ERRMSG$
ON ERROR SKIP
PRINT CALL("nothing", 1)
PRINT MM.ERRMSG$
ON ERROR SKIP
CALL "twice", 1
PRINT MM.ERRMSG$
