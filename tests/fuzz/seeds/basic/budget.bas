FOR i = 1 TO 1E9
  PAUSE 1000
  x$ = x$ + "ab"
  IF LEN(x$) > 200 THEN x$ = ""
NEXT
