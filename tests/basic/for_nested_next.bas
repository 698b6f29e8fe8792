FOR y% = 0 TO 1: FOR x% = 0 TO 2
  PRINT x% + y% * 10;
NEXT x%: NEXT y%
PRINT
FOR a = 1 TO 2
FOR b = 1 TO 2
PRINT a * 10 + b;
NEXT b, a
PRINT
