' PAUSE advances the headless clock by its argument, TIMER reads it; a
' loop that only polls still moves time forward (5 us a statement)
t = TIMER
PAUSE 250
PRINT INT(TIMER - t)
t = TIMER
FOR i = 1 TO 1000: NEXT i
PRINT TIMER - t > 4 AND TIMER - t < 6
PAUSE 0.5
