' RAY RENDER keeps a distance and wall type per column: facing a wall one
' and a half cells away, the centre column sees it at 1.5 (the
'' perpendicular distance, so the edge columns see the flat wall at 1.5
' too: no fisheye); RAY(DIST)/RAY(WALL) cover every column
MODE 2
DIM INTEGER m%(24)
m%() = 1,1,1,1,1, 1,0,0,0,1, 1,0,0,0,2, 1,0,0,0,1, 1,1,1,1,1
FRAMEBUFFER CREATE
FRAMEBUFFER WRITE F
RAY MAP 5, 5, m%()
RAY CAMERA 2.5, 2.5, 0, 60
RAY RENDER
PRINT RAY(DIST 160); RAY(WALL 160); RAY(DIST 0); RAY(DIST 319); RAY(WALL 319)
' the wall colour (type 2: GREEN pattern 1) at the centre of the screen,
' and the default black floor / cyan ceiling above and below it
PRINT HEX$(PIXEL(160, 239)); " "; HEX$(PIXEL(160, 0))
