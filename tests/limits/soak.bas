' soak.bas - the load the soak and leak runs put on raymite: a 256 x 256
' map, 32 sprites from 5 buffers, 8 doors opening and closing, the camera
' turning and walking, a cast, a cell rewritten and a sprite buffer freed
' and reloaded every frame, minimap and HUD text, all into F and copied to
' N. It never ends by itself: run it with --frames N (headless), every
' FRAMEBUFFER COPY to N is one frame.
OPTION EXPLICIT
CONST MW = 256
CONST MH = 256
DIM INTEGER world%(MW * MH - 1)
DIM INTEGER x%, y%, i%, f%, b%, t%
DIM FLOAT a!, d!
DIM s$

MODE 2
FRAMEBUFFER CREATE
FRAMEBUFFER WRITE F

' walls round the edge, a pillar every 8 cells, a door row at y = 120
FOR y% = 0 TO MH - 1
  FOR x% = 0 TO MW - 1
    IF x% = 0 OR y% = 0 OR x% = MW - 1 OR y% = MH - 1 THEN
      world%(y% * MW + x%) = 1 + (x% + y%) MOD 15
    ELSEIF x% MOD 8 = 0 AND y% MOD 8 = 0 THEN
      world%(y% * MW + x%) = 2 + (x% \ 8) MOD 10
    ENDIF
  NEXT x%
NEXT y%
FOR i% = 0 TO 7
  world%(120 * MW + 121 + i% * 2) = 16 + i%
NEXT i%
RAY MAP MW, MH, world%()
RAY CAMERA 124.5, 124.5, 0, 66
RAY COLOUR 12, 3, 8, 1, 1, 3

' sprite buffers 1-5: 8 x 8 images of different colours
DIM INTEGER px%(63)
FOR b% = 1 TO 5
  FOR i% = 0 TO 63
    IF (i% MOD 8 + i% \ 8 + b%) MOD 3 THEN px%(i%) = RGB(255, 40 * b%, 0) ELSE px%(i%) = 0
  NEXT i%
  SPRITE LOADARRAY b%, 8, 8, px%()
NEXT b%
SPRITE SET TRANSPARENT 0

DO
  f% = f% + 1
  ' the camera walks a slow circle; walls and pillars make it slide
  RAY TURN 1.5
  RAY MOVE 0.08, 0.02 * SIN(f% / 30)
  ' 32 sprites circling the camera
  FOR i% = 0 TO 31
    a! = f% / 20 + i% * 0.19635
    d! = 2 + (i% MOD 4)
    RAY SPRITE i%, 1 + i% MOD 5, RAY(CAMX) + d! * COS(a!), RAY(CAMY) + d! * SIN(a!)
  NEXT i%
  ' 8 doors, each sliding open and shut on its own phase
  FOR i% = 0 TO 7
    t% = (f% + i% * 5) MOD 40
    IF t% > 20 THEN t% = 40 - t%
    RAY DOOR 121 + i% * 2, 120, t% / 20
  NEXT i%
  ' a cell that appears and disappears, a cast, a reloaded buffer
  RAY CELL 130, 130, (f% MOD 2) * 3
  RAY CAST RAY(CAMA)
  SPRITE CLOSE 5
  SPRITE LOADARRAY 5, 8, 8, px%()
  RAY RENDER
  RAY MINIMAP 2, 2, 64
  s$ = "frame " + STR$(f%) + " dist " + STR$(RAY(CASTDIST), 0, 2)
  TEXT 70, 2, s$, "LT", 7, 1, RGB(WHITE), -1
  FRAMEBUFFER COPY F, N
LOOP
