i = 10
DO
  PRINT i;
  i = i + 1
LOOP WHILE i < 3
PRINT
DO
  i = i - 1
LOOP UNTIL i <= 5
PRINT i
