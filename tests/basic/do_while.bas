i = 0
DO WHILE i < 3
  PRINT i;
  i = i + 1
LOOP
PRINT
DO UNTIL i = 0
  i = i - 1
LOOP
PRINT i
DO WHILE 0
  PRINT "never"
LOOP
PRINT "x"
