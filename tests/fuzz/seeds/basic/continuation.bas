'FZ C
PRINT 1 + _
 2
x$ = "continued" _
 + " line"
PRINT x$
