FUNCTION f$(n)
  f$ = "small"
  IF n < 5 THEN EXIT FUNCTION
  f$ = "big"
END FUNCTION
PRINT f$(1); " "; f$(9)
