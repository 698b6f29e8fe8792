DO WHILE a < 2
  a = a + 1: b = 0
  DO
    b = b + 1
    PRINT a * 10 + b;
  LOOP UNTIL b = 2
LOOP
PRINT
