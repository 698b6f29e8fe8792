' GEM HUNT - a small RAY game with the engines beside the raycaster:
'  - the 3D view is RAY RENDER into the framebuffer F,
'  - the automap in the top right corner is a TILEMAP (4 x 4 pixel tiles
'    from gemhunt.bmp, put in flash slot 1 with FLASH LOAD IMAGE) with a
'    TILEMAP SPRITE for the player,
'  - the HUD (crosshair and one gem icon per gem found) is SPRITE WRITE of
'    sprite buffers that the RAY sprites share the store with,
'  - it is played with a gamepad (channel 3: d-pad or left stick, START
'    quits) or the keyboard (w/s move, a/d turn, ESC quits).
' Find the three gems; the run ends when all three are found.
OPTION EXPLICIT
CONST W = 12, H = 12, TILE = 4, MAPX = 268, MAPY = 4
DIM INTEGER map%(W * H - 1), gx%(2), gy%(2), got%(2)
DIM INTEGER i, x, y, b, lx, found, tick
DIM FLOAT dx, dy
DIM k$
MODE 2

' ---- the automap's tile set, gemhunt.bmp beside the program (16 x 4: 1
' green wall, 2 red wall, 3 gem, 4 player), put in flash slot 1 as the
' tilemap manual does it (on the device once would do: the slot keeps it)
FLASH LOAD IMAGE 1, "gemhunt.bmp", O
TILEMAP CREATE level, 1, 1, TILE, TILE, 4, W, H
TILEMAP SPRITE CREATE 1, 1, 4, 0, 0

' ---- the same level for the raycaster (the tile numbers are wall types)
RESTORE level
FOR i = 0 TO W * H - 1 : READ map%(i) : NEXT
RAY MAP W, H, map%()
RAY COLOUR 12, 3, 8, 1, 1, 3
RAY CAMERA 1.5, 1.5, 0, 66
FOR i = 0 TO 2
  READ gx%(i), gy%(i)
  TILEMAP SET 1, gx%(i), gy%(i), 3
NEXT

' ---- sprite buffers: 1 the gem in the world, 2 the HUD gem, 3 the crosshair
DIM INTEGER gem%(63), icon%(35), cross%(24)
FOR y = 0 TO 7 : FOR x = 0 TO 7
  gem%(y * 8 + x) = 0
  IF ABS(x - 3.5) + ABS(y - 3.5) < 4 THEN gem%(y * 8 + x) = RGB(YELLOW)
  IF ABS(x - 3.5) + ABS(y - 3.5) < 2 THEN gem%(y * 8 + x) = RGB(WHITE)
NEXT : NEXT
FOR y = 0 TO 5 : FOR x = 0 TO 5
  icon%(y * 6 + x) = 0
  IF ABS(x - 2.5) + ABS(y - 2.5) < 3 THEN icon%(y * 6 + x) = RGB(YELLOW)
NEXT : NEXT
FOR i = 0 TO 24 : cross%(i) = 0 : NEXT
FOR i = 0 TO 4 : cross%(i * 5 + 2) = RGB(WHITE) : cross%(10 + i) = RGB(WHITE) : NEXT
SPRITE LOADARRAY 1, 8, 8, gem%()
SPRITE LOADARRAY 2, 6, 6, icon%()
SPRITE LOADARRAY 3, 5, 5, cross%()
FOR i = 0 TO 2 : RAY SPRITE i, 1, gx%(i) + 0.5, gy%(i) + 0.5 : NEXT

FRAMEBUFFER CREATE
FRAMEBUFFER WRITE F
DO
  tick = tick + 1
  ' ---- input: gamepad 3 (d-pad bits UP 7, DOWN 5, LEFT 8, RIGHT 6,
  ' START 1; the left stick), then the keyboard
  b = DEVICE(GAMEPAD 3, B)
  lx = DEVICE(GAMEPAD 3, LX)
  k$ = LCASE$(INKEY$)
  IF (b AND 2) OR k$ = CHR$(27) THEN EXIT DO
  IF (b AND 128) OR k$ = "w" THEN RAY MOVE 0.1
  IF (b AND 32) OR k$ = "s" THEN RAY MOVE -0.1
  IF (b AND 256) OR k$ = "a" OR (lx > 0 AND lx < 64) THEN RAY TURN -5
  IF (b AND 64) OR k$ = "d" OR lx > 192 THEN RAY TURN 5
  ' ---- gems within half a cell are found
  FOR i = 0 TO 2
    dx = RAY(CAMX) - gx%(i) - 0.5 : dy = RAY(CAMY) - gy%(i) - 0.5
    IF got%(i) = 0 AND dx * dx + dy * dy < 0.36 THEN
      got%(i) = 1 : found = found + 1
      RAY SPRITE REMOVE i
      TILEMAP SET 1, gx%(i), gy%(i), 0
      PRINT "gem"; found; " at"; gx%(i); ","; gy%(i); " frame"; tick
    ENDIF
  NEXT
  ' ---- the frame: 3D view, automap, HUD
  RAY RENDER
  TILEMAP DRAW 1, F, 0, 0, MAPX, MAPY, W * TILE, H * TILE
  BOX MAPX - 1, MAPY - 1, W * TILE + 2, H * TILE + 2, 1, RGB(WHITE)
  TILEMAP SPRITE MOVE 1, MAPX + INT(RAY(CAMX) * TILE) - 2, MAPY + INT(RAY(CAMY) * TILE) - 2
  TILEMAP SPRITE DRAW F, 0
  SPRITE WRITE 3, MM.HRES \ 2 - 2, MM.VRES \ 2 - 2
  FOR i = 1 TO found : SPRITE WRITE 2, 4 + (i - 1) * 8, MM.VRES - 10 : NEXT
  FRAMEBUFFER COPY F, N, B
  IF found = 3 THEN EXIT DO
LOOP
IF found = 3 THEN PRINT "All 3 gems found in"; tick; " frames" ELSE PRINT "Gems found:"; found
FRAMEBUFFER WRITE N
TILEMAP CLOSE
RAY CLOSE
END

' the level, 12 x 12: a ring corridor round a block, walls of types 1, 2
level:
DATA 1,1,1,1,1,1,1,1,1,1,1,1
DATA 1,0,0,0,0,0,0,0,0,0,0,1
DATA 1,0,2,2,2,2,2,2,2,2,0,1
DATA 1,0,2,0,0,0,0,0,0,2,0,1
DATA 1,0,2,0,1,1,1,1,0,2,0,1
DATA 1,0,2,0,1,0,0,1,0,2,0,1
DATA 1,0,2,0,1,0,0,1,0,2,0,1
DATA 1,0,2,0,1,1,1,1,0,2,0,1
DATA 1,0,2,0,0,0,0,0,0,2,0,1
DATA 1,0,2,2,2,2,2,2,2,2,0,1
DATA 1,0,0,0,0,0,0,0,0,0,0,1
DATA 1,1,1,1,1,1,1,1,1,1,1,1
' the gems: cells (column, row)
DATA 6, 1, 10, 6, 4, 10
