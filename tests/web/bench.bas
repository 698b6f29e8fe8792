' tests/web/bench.bas - interpreter and engine speed, for docs/web.md:
' statements in a plain loop, then frames of the demo's kind of view.
DIM INTEGER i, a, map%(63)
DIM FLOAT t
t = TIMER
FOR i = 1 TO 2000000
  a = a + i * 2
NEXT i
PRINT "loop:"; INT(TIMER - t); " ms"
MODE 2
FOR i = 0 TO 63
  IF i < 8 OR i > 55 OR i MOD 8 = 0 OR i MOD 8 = 7 OR i = 27 THEN map%(i) = 1 + i MOD 5
NEXT i
FRAMEBUFFER CREATE
FRAMEBUFFER WRITE F
RAY MAP 8, 8, map%()
RAY CAMERA 2.5, 2.5, 30, 66
RAY COLOUR 12, 3, 8, 1, 1, 3
t = TIMER
FOR i = 1 TO 600
  RAY RENDER
  RAY TURN 1.8
  FRAMEBUFFER COPY F, N
NEXT i
PRINT "render:"; INT(TIMER - t); " ms"
