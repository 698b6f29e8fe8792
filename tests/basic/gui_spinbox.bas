' SPINBOX: a click on the right arrow (the right h pixels) adds the step,
' one on the left takes it away; held, it repeats after 500 ms, then every
' 100 ms (a 750 ms hold: 4 steps, at 0, 500, 600, 700 ms), each a new touch (the down routine runs
' each time); the value stays within min..max (CTRLVAL clamps too).
MODE 2
GUI INTERRUPT Down
GUI SPINBOX #1, 10, 10, 120, 30, RGB(WHITE), RGB(BLUE), 1, 0, 100
n = 0
DO : LOOP UNTIL TIMER > 2500
PRINT CTRLVAL(#1); n
CTRLVAL(#1) = 500
PRINT CTRLVAL(#1)
CTRLVAL(#1) = -3
PRINT CTRLVAL(#1)
SUB Down
  n = n + 1
END SUB
