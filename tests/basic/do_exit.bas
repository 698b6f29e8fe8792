DO
  n = n + 1
  IF n = 4 THEN EXIT DO
LOOP
PRINT n
DO
  m = m + 1
  IF m > 2 THEN EXIT
LOOP
PRINT m
