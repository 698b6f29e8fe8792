SUB r(n)
  FOR i = 1 TO 1
    r n + 1
  NEXT
END SUB
r 1
