' PLAY's end-of-play interrupts on the headless virtual clock.
' TONE 441 Hz for 200 ms: the firmware rounds to whole cycles of 100
' frames: 8800 frames at 44100 = 199.546 ms
t0 = TIMER
PLAY TONE 441, 441, 200, done
PRINT "started"
PAUSE 1000
PRINT "tone"; n; INT(t1 - t0)
' ARRAY: 4410 samples at 11025 Hz = 400 ms; a label target with IRETURN
DIM l%(1102), r%(1102)
t0 = TIMER
PLAY ARRAY l%(), r%(), 11025, 0, 4410, fin
PAUSE 1000
PRINT "array"; m; INT(t1 - t0)
' PLAY STOP runs the interrupt of a play that has not ended
PLAY TONE 441, 441, 5000, done
PAUSE 100
PLAY STOP
PRINT "stopped"; n
PAUSE 6000
PRINT "once"; n
' PLAY PAUSE holds the end: 1000 ms = 300 + (500 held) + 700
t0 = TIMER
PLAY TONE 441, 441, 1000, done
PAUSE 300
PLAY PAUSE
PAUSE 500
PLAY RESUME
PAUSE 1000
PRINT "resumed"; n; INT(t1 - t0)
' never nested: the end (199.5 ms) falls in a SETTICK routine (100-400 ms),
' so it runs when that routine has ended
t0 = TIMER
SETTICK 100, slow
PLAY TONE 441, 441, 200, done
PAUSE 1000
PRINT "waited"; n; INT(t1 - t0); INT(t2 - t0)
' SAMPLE ends after its release: found after the PAUSE it ended in
DIM w%(99)
PLAY SAMPLE w%(), w%(), 440, 1, 1, 50, 10, done
PAUSE 100
PLAY RELEASE
PAUSE 100
PRINT "sample"; n
' a play without an interrupt drops the one before
PLAY TONE 441, 441, 100, done
PLAY TONE 441, 441, 100
PAUSE 300
PRINT "dropped"; n
END
SUB done
  n = n + 1
  t1 = TIMER
  PRINT "done"; n
END SUB
fin:
  m = m + 1
  t1 = TIMER
  IRETURN
SUB slow
  SETTICK 0, 0
  PAUSE 300
  t2 = TIMER
END SUB
