' the width may not pass the right edge: w is 1 to MM.HRES - x (MODE 1: 640)
SAVE IMAGE "x", 600, 0, 41, 1
