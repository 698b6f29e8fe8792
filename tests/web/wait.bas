' tests/web/wait.bas - 120 FRAMEBUFFER WAITs take 2 s at 60 Hz
DIM FLOAT t
DIM INTEGER i
t = TIMER
FOR i = 1 TO 120
  FRAMEBUFFER WAIT
NEXT i
PRINT "waited"; INT(TIMER - t); " ms"
