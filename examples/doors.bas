' The raycaster manual's door snippets (Implementing Doors), made runnable:
' a 9x5 room split by a wall at x=4 with the door at (4, 2). The door is
' set up both ways the manual shows, opened, walked through and closed.
MODE 2
CLS
DIM INTEGER map%(44), i
DIM FLOAT door_offset!
DIM INTEGER door_x, door_y
door_x = 4
door_y = 2
FOR i = 0 TO 44
  READ map%(i)
NEXT i

FRAMEBUFFER CREATE
FRAMEBUFFER WRITE F
RAY MAP 9, 5, map%()
RAY CAMERA 1.5, 2.5, 0, 66
RAY COLOUR 12, 3, 8, 1, 1, 3

' Place a door wall (type 31 has door flag set by default)
RAY CELL door_x, door_y, 31

' Or define a custom door type (e.g. red/rust with pattern 7)
RAY DEFINE 5, 8, 10, 7, 1
RAY CELL door_x, door_y, 5

RAY RENDER
FRAMEBUFFER COPY F, N
PRINT "closed: cell"; RAY(CELL door_x, door_y); " offset"; RAY(DOOR door_x, door_y)

' Start opening: create a door slot and animate over multiple frames
door_offset! = 0.0
DO WHILE door_offset! < 1.0
    door_offset! = door_offset! + 0.1
    IF door_offset! > 1.0 THEN door_offset! = 1.0
    RAY DOOR door_x, door_y, door_offset!
    RAY RENDER
    FRAMEBUFFER COPY F, N
    PAUSE 50
LOOP
' Door is now fully open - player can walk through
PRINT "open: offset"; RAY(DOOR door_x, door_y)

FOR i = 1 TO 25
  RAY MOVE 0.2
  RAY RENDER
  FRAMEBUFFER COPY F, N
  PAUSE 50
NEXT i
PRINT "walked to x"; RAY(CAMX)
FOR i = 1 TO 18
  RAY TURN 10
  RAY RENDER
  FRAMEBUFFER COPY F, N
  PAUSE 50
NEXT i

' Close: animate offset back to 0, then release the slot
DO WHILE door_offset! > 0.0
    door_offset! = door_offset! - 0.1
    IF door_offset! < 0.0 THEN door_offset! = 0.0
    RAY DOOR door_x, door_y, door_offset!
    RAY RENDER
    FRAMEBUFFER COPY F, N
    PAUSE 50
LOOP
RAY DOOR CLOSE door_x, door_y
' Door is fully closed and slot is released
PRINT "closed again: offset"; RAY(DOOR door_x, door_y)
RAY CLOSE
FRAMEBUFFER CLOSE

' 9 x 5 cells, row by row; the 2 in the middle of the x=4 wall is replaced
' by the door
DATA 1,1,1,1,1,1,1,1,1
DATA 1,0,0,0,1,0,0,0,1
DATA 1,0,0,0,2,0,0,0,1
DATA 1,0,0,0,1,0,0,0,1
DATA 1,1,1,1,1,1,1,1,1
