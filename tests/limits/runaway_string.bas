' A string that grows without end: String too long at 256 characters.
DO
  s$ = s$ + "x"
  n = n + 1
LOOP
