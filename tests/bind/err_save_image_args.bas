' SAVE IMAGE takes a name, or a name and all of x, y, w, h (firmware: Invalid syntax)
SAVE IMAGE "x", 1, 2
