' MODE 1 is 1 bit a pixel: any colour but 0 sets a pixel (5 too, black in
' RGB121: the firmware tests the colour itself), which reads back as its
' tile's foreground, white after MODE 1
PIXEL 1, 1, RGB(RED)
PIXEL 2, 1, RGB(BLACK)
PIXEL 3, 1, 5
PRINT HEX$(PIXEL(1, 1)); " "; HEX$(PIXEL(2, 1)); " "; HEX$(PIXEL(3, 1))
