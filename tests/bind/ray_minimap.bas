' RAY MINIMAP: a 4x4 map at size 8 is 2 pixels a cell, inside a MYRTLE
' border; walls in their fg colour, empty black, the camera a white dot
MODE 2
DIM INTEGER m%(15)
m%() = 1,1,1,1, 1,0,0,1, 1,0,0,1, 1,1,1,1
RAY MAP 4, 4, m%()
RAY CAMERA 2.5, 2.5, 0
CLS RGB(BLUE)
RAY MINIMAP 10, 20, 8
PRINT HEX$(PIXEL(9, 19)); " "; HEX$(PIXEL(18, 28)); " "; HEX$(PIXEL(9, 24))
PRINT HEX$(PIXEL(10, 20)); " "; HEX$(PIXEL(17, 27)); " "; HEX$(PIXEL(12, 22))
PRINT HEX$(PIXEL(15, 25)); " "; HEX$(PIXEL(8, 19)); " "; HEX$(PIXEL(19, 29))
