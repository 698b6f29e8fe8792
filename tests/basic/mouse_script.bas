' The mouse of channel 2 from the key script (mouse_script.keys): values
' worked out by hand from the script's ticks (1/60 s). Positions X=100,
' Y=50 at tick 0; left pressed at ticks 10 (3 ticks), 20, 60, 70, 100, 140;
' the wheel turned 3 and the right button held from tick 30; X=4000 at 40
' (clamped to MM.HRES - 1 = 319); the wheel -2 at 150 and Y=30 at 160.
' A double click: a press within 500 ms of the release that follows a
' press (ticks 10/20: release at 216.7 ms, press at 333.3 ms; 60/70) but
' not 100/140 (650 ms apart). The interrupt runs at every left press.
MODE 2
OPTION CONSOLE SERIAL
presses = 0
MOUSE INTERRUPT ENABLE 2, clicked
waitto 100 : dump "start"
waitto 180 : dump "left down"
waitto 250 : dump "left up"
waitto 340 : dump "second"
PRINT "double"; DEVICE(MOUSE 2, D); DEVICE(MOUSE 2, D)
waitto 520 : dump "wheel right"
waitto 700 : dump "clamped"
waitto 1180 : PRINT "double again"; DEVICE(MOUSE 2, D)
waitto 2400 : PRINT "slow pair"; DEVICE(MOUSE 2, D)
MOUSE SET 2, 10, 20, -7
dump "set"
waitto 2550 : dump "wheel after set"
waitto 2700 : dump "moved"
PRINT "presses"; presses
PRINT "channel 3"; DEVICE(MOUSE 3, X); DEVICE(MOUSE 3, L); " T"; DEVICE(MOUSE 2, T)
MOUSE INTERRUPT DISABLE 2
ON ERROR SKIP : x = DEVICE(MOUSE 2, Q) : PRINT MM.ERRMSG$
ON ERROR SKIP : x = DEVICE(MOUSE 5, X) : PRINT MM.ERRMSG$
ON ERROR SKIP : MOUSE SET 1, 0, 0 : PRINT MM.ERRMSG$
ON ERROR SKIP : MOUSE SET 2, 320, 0 : PRINT MM.ERRMSG$
ON ERROR SKIP : MOUSE SET 2, 0 : PRINT MM.ERRMSG$
ON ERROR SKIP : MOUSE CLOSE 2 : PRINT MM.ERRMSG$
ON ERROR SKIP : MOUSE FOO : PRINT MM.ERRMSG$
MOUSE OPEN 2, GP0, GP1
MOUSE CLOSE 2
PRINT "open and close"
SUB dump(t$)
  PRINT t$; DEVICE(MOUSE 2, X); DEVICE(MOUSE 2, Y); DEVICE(MOUSE 2, L); DEVICE(MOUSE 2, R); DEVICE(MOUSE 2, M); DEVICE(MOUSE 2, W); DEVICE(MOUSE 2, B)
END SUB
SUB waitto(ms)
  DO WHILE TIMER < ms : PAUSE 5 : LOOP
END SUB
SUB clicked
  presses = presses + 1
END SUB
