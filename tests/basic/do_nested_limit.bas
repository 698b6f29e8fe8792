SUB r(n)
  DO
    IF n < 25 THEN r(n + 1)
    EXIT DO
  LOOP
END SUB
r 1
