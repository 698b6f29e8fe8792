' RAY COLOUR: the 2-argument solid form and the 6-argument patterned form
' (also spelt COLOR); seen through PIXEL() on the floor and ceiling rows
MODE 2
DIM INTEGER m%(8)
m%() = 0,0,0, 0,0,0, 0,0,0
RAY MAP 3, 3, m%()
RAY CAMERA 1.5, 1.5, 0, 60
RAY COLOUR 8, 1
RAY RENDER
PRINT HEX$(PIXEL(160, 239)); " "; HEX$(PIXEL(160, 0))
RAY COLOR 4, 15
RAY RENDER
PRINT HEX$(PIXEL(160, 239)); " "; HEX$(PIXEL(160, 0))
' pattern 0 is solid: every texel is the foreground
RAY COLOUR 14, 9, 2, 3, 0, 0
RAY RENDER
PRINT HEX$(PIXEL(100, 230)); " "; HEX$(PIXEL(100, 5))
