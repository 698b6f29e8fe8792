' SETTICK: timer routines (a SUB, or a label ending in IRETURN) run between
' statements and during PAUSE on the (virtual) clock; period 0 stops one;
' PAUSE / RESUME hold it; a routine is never interrupted itself (a routine
' longer than its period runs again straight after its return, as the
' firmware checks for interrupts after the IRETURN too, so slow stops
' itself after three runs)
SETTICK 100, tick
SETTICK 250, lab, 2
PAUSE 1000
SETTICK 0, 0
SETTICK 0, 0, 2
PRINT "ticks"; n; " lab"; m
SETTICK 50, slow, 3
PAUSE 1000
PRINT "slow"; s; " nested"; nest
SETTICK 50, quick, 3
PAUSE 100
SETTICK PAUSE, quick, 3
k = q
PAUSE 500
PRINT "held"; q = k
SETTICK RESUME, quick, 3
PAUSE 60
SETTICK 0, 0, 3
PRINT "resumed"; q > k
END
SUB tick
  n = n + 1
END SUB
SUB slow
  depth = depth + 1
  IF depth > 1 THEN nest = 1
  s = s + 1
  PAUSE 120
  depth = depth - 1
  IF s >= 3 THEN SETTICK 0, 0, 3
END SUB
SUB quick
  q = q + 1
END SUB
lab:
  m = m + 1
  IRETURN
