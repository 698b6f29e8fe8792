SUB greet(name$, n)
  PRINT "hi "; name$; n
END SUB
greet "bob", 3
greet("amy", 4)
CALL "greet", "cal", 5
call "GREET", "up", 6
