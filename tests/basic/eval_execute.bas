' EVAL(s$) evaluates an expression of any type in the program's state;
' EXECUTE cmd$ runs one statement (a SUB call, GOSUB, a single-line IF);
' ':' is refused as on the firmware, jumps and loops are errors (eval_execute_blocks)
x = 3
q$ = CHR$(34)
PRINT EVAL("x * 2 + 1")
PRINT EVAL(q$ + "ab" + q$ + "+" + q$ + "cd" + q$)
a$ = "LEN(" + q$ + "hello" + q$ + ")"
PRINT EVAL(a$)
PRINT EVAL("&HFF") + 1
EXECUTE "PRINT " + q$ + "hi" + q$ + "; x"
EXECUTE "y = 7"
PRINT y
SUB s(n)
  PRINT "in s"; n
END SUB
EXECUTE "s 5"
EXECUTE "IF x = 3 THEN PRINT 33 ELSE PRINT 44"
EXECUTE "IF x = 4 THEN PRINT 33 ELSE PRINT 44"
EXECUTE "GOSUB g1"
PRINT "back"
ON ERROR SKIP
EXECUTE "PRINT 1 : PRINT 2"
PRINT MM.ERRMSG$
ON ERROR SKIP
PRINT EVAL("1/0")
PRINT MM.ERRMSG$
ON ERROR SKIP
EXECUTE "GOTO g1"
PRINT MM.ERRMSG$
ON ERROR SKIP
EXECUTE "FOR i = 1 TO 3"
PRINT MM.ERRMSG$
FOR k = 1 TO 200
 z = EVAL("k + 1")
NEXT
PRINT z
PRINT EVAL("EVAL(" + q$ + "2+2" + q$ + ")")
b$ = "EVAL(b$)"
ON ERROR SKIP
PRINT EVAL(b$)
PRINT MM.ERRMSG$

END
g1:
PRINT "in g1"
RETURN
