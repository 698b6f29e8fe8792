' The raycaster manual's Typical Game Loop, made runnable: a 10 x 8 map
' with a door (wall type 16) that SPACE opens when the camera is close and
' facing it, two sprites from gameloop.spr, and the manual's keys:
' w/s move, a/d turn, SPACE use, ESC quit.
MODE 2
CLS
' ... define map array ...
DIM INTEGER map%(79), i
DIM FLOAT start_x, start_y, start_angle
DIM INTEGER floor_fg, ceil_fg, floor_bg, ceil_bg, floor_pat, ceil_pat
DIM INTEGER w, h
DIM k$
w = 10
h = 8
FOR i = 0 TO w * h - 1
  READ map%(i)
NEXT i
start_x = 1.5
start_y = 1.5
start_angle = 0
floor_fg = 12
ceil_fg = 3
floor_bg = 8
ceil_bg = 1
floor_pat = 1
ceil_pat = 3
FRAMEBUFFER CREATE
FRAMEBUFFER WRITE F

RAY MAP w, h, map%()
RAY CAMERA start_x, start_y, start_angle, 66
RAY COLOUR floor_fg, ceil_fg, floor_bg, ceil_bg, floor_pat, ceil_pat

' ... load sprites, place them ...
SPRITE LOAD "gameloop.spr", 1
RAY SPRITE 0, 1, 8.5, 3.5
RAY SPRITE 1, 2, 7.5, 5.5

DO
k$ = INKEY$
IF k$ = CHR$(27) THEN EXIT DO

' Movement
IF k$ = "w" THEN RAY MOVE 0.15
IF k$ = "s" THEN RAY MOVE -0.15
IF k$ = "a" THEN RAY TURN -5
IF k$ = "d" THEN RAY TURN 5

' Interaction
IF k$ = " " THEN
    RAY CAST RAY(CAMA)
    IF RAY(CASTDIST) < 2.0 THEN
        ' ... handle what was hit ...
        IF RAY(DEFINE RAY(CASTWALL), 3) = 1 THEN
            RAY DOOR RAY(CASTX), RAY(CASTY), 1
            PRINT "opened the door at"; RAY(CASTX); ","; RAY(CASTY)
        ENDIF
    ENDIF
ENDIF

' Render
RAY RENDER
RAY MINIMAP 2, 2, 48
FRAMEBUFFER COPY F, N
LOOP

PRINT "camera at"; RAY(CAMX); ","; RAY(CAMY)
RAY CLOSE
FRAMEBUFFER CLOSE

' 10 x 8 cells: a room, a wall at x=5 with the door (16) at (5, 1)
DATA 1,1,1,1,1,1,1,1,1,1
DATA 1,0,0,0,0,16,0,0,0,1
DATA 1,0,0,0,0,1,0,0,0,1
DATA 1,0,0,2,0,1,0,0,0,1
DATA 1,0,0,2,0,1,0,0,0,1
DATA 1,0,0,0,0,3,0,0,0,1
DATA 1,0,0,0,0,1,0,0,0,1
DATA 1,1,1,1,1,1,1,1,1,1
