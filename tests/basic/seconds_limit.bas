' --seconds ends a run that never draws: an INKEY$ wait, a PAUSE
PRINT "waiting"
DO WHILE INKEY$ = "" : LOOP
PRINT "not reached"
