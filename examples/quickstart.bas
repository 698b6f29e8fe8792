MODE 2
CLS
DIM INTEGER map%(15)
' A simple 4x4 map: walls around the edge, open centre
map%() = 1,1,1,1, 1,0,0,1, 1,0,0,1, 1,1,1,1

FRAMEBUFFER CREATE
FRAMEBUFFER WRITE F

RAY MAP 4, 4, map%()
RAY CAMERA 2.5, 2.5, 0, 66
RAY COLOUR 12, 3, 8, 1, 1, 3

DO
    RAY RENDER
    FRAMEBUFFER COPY F, N
    k$ = INKEY$
    IF k$ = "w" THEN RAY MOVE 0.1
    IF k$ = "s" THEN RAY MOVE -0.1
    IF k$ = "a" THEN RAY TURN -5
    IF k$ = "d" THEN RAY TURN 5
    IF k$ = CHR$(27) THEN EXIT DO
LOOP

RAY CLOSE
FRAMEBUFFER CLOSE
