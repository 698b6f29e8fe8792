x = 1
foo 5
PRINT "back"; x
y = f(2)
PRINT "y"; y
GOSUB g
PRINT "done"
END
g:
  PRINT "in g"
  END
  PRINT "g resumed"
RETURN
SUB foo a
  LOCAL b = a * 2
  ERROR "oops"
  PRINT "foo resumed"; a; b
  x = x + 1
END SUB
FUNCTION f(n)
  f = n * 10
  PRINT 1 / 0
  f = f + 1
END FUNCTION
SUB MM.END
  PRINT "mm.end"
END SUB
