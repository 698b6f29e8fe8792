' Ctrl-C breaks by default (the key script's CTRL-C), and the key is not queued
t = TIMER
DO
  k$ = INKEY$
  IF k$ <> "" THEN PRINT "key"; ASC(k$)
LOOP UNTIL TIMER - t > 2000
PRINT "not reached"
