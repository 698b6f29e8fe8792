' A RAY maze with a TILEMAP automap: the same DATA is the raycaster's map
' and the automap's cells (0 = open floor, not drawn; 1, 2 = wall types,
' tiles 1 and 2 of a 4 x 4 tile set made here and kept in flash slot 1).
' The player is a TILEMAP sprite (tile 3) moved over the automap each
' frame, and a second one marks the goal. w/s move, a/d turn, ESC quits.
OPTION EXPLICIT
CONST W = 12, H = 10, T = 4
CONST MAPX = 320 - W * T - 4, MAPY = 4
DIM INTEGER map%(W * H - 1), i
DIM k$
MODE 2
CLS
' the tile set: two wall colours, the player, the goal
BOX 0, 0, T, T, 0, , RGB(WHITE)
BOX T, 0, T, T, 0, , RGB(CYAN)
BOX 2 * T, 0, T, T, 0, , RGB(BLACK)
BOX 2 * T + 1, 1, 2, 2, 0, , RGB(RED)
BOX 3 * T, 0, T, T, 0, , RGB(BLACK)
BOX 3 * T + 1, 1, 2, 2, 0, , RGB(YELLOW)
SAVE IMAGE "A:/automap.bmp", 0, 0, 4 * T, T
FLASH LOAD IMAGE 1, "A:/automap.bmp", O
FOR i = 0 TO W * H - 1
  READ map%(i)
NEXT i
TILEMAP CREATE maze, 1, 1, T, T, 4, W, H
TILEMAP SPRITE CREATE 1, 1, 3, 0, 0
TILEMAP SPRITE CREATE 2, 1, 4, MAPX + 10 * T, MAPY + 8 * T
FRAMEBUFFER CREATE
FRAMEBUFFER WRITE F
RAY MAP W, H, map%()
RAY CAMERA 1.5, 1.5, 0, 66
RAY COLOUR 12, 3, 8, 1, 1, 3
DO
  k$ = INKEY$
  IF k$ = CHR$(27) THEN EXIT DO
  IF k$ = "w" THEN RAY MOVE 0.15
  IF k$ = "s" THEN RAY MOVE -0.15
  IF k$ = "a" THEN RAY TURN -5
  IF k$ = "d" THEN RAY TURN 5
  RAY RENDER
  ' the automap: a dark panel, the walls, then the markers over it
  BOX MAPX - 2, MAPY - 2, W * T + 4, H * T + 4, 1, RGB(WHITE), RGB(BLACK)
  TILEMAP DRAW 1, F, 0, 0, MAPX, MAPY, W * T, H * T
  TILEMAP SPRITE MOVE 1, MAPX + INT(RAY(CAMX) * T) - T \ 2, MAPY + INT(RAY(CAMY) * T) - T \ 2
  TILEMAP SPRITE DRAW F, 0
  IF INT(RAY(CAMX)) = 10 AND INT(RAY(CAMY)) = 8 THEN TEXT 160, 120, "GOAL!", CM
  FRAMEBUFFER COPY F, N
  FRAMEBUFFER WAIT
LOOP
TILEMAP CLOSE
RAY CLOSE
FRAMEBUFFER CLOSE
' the maze, row by row (walls of type 1 and 2)
maze:
DATA 1,1,1,1,1,1,1,1,1,1,1,1
DATA 1,0,0,0,1,0,0,0,0,0,0,1
DATA 1,0,2,0,1,0,2,2,2,2,0,1
DATA 1,0,2,0,0,0,0,0,0,2,0,1
DATA 1,0,2,2,2,2,2,2,0,2,0,1
DATA 1,0,0,0,0,0,0,2,0,2,0,1
DATA 1,1,1,1,1,1,0,2,0,2,0,1
DATA 1,0,0,0,0,0,0,2,0,0,0,1
DATA 1,0,2,2,2,2,2,2,2,2,0,1
DATA 1,1,1,1,1,1,1,1,1,1,1,1
