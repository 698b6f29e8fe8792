' SPRITE LOAD of a .spr file relative to the program's folder, into
' buffers start.. (".spr" appended when the name has none); the images are
' seen by RAY SPRITE; SPRITE CLOSE frees a buffer, CLOSE ALL every one
SPRITE LOAD "two.spr", 3
RAY SPRITE 0, 3, 1, 1
RAY SPRITE 1, 4, 2, 2
SPRITE LOAD "two", 10
RAY SPRITE 2, 11, 3, 3
PRINT RAY(SPRITES)
SPRITE CLOSE 3
SPRITE CLOSE #4
SPRITE CLOSE ALL
SPRITE CLOSE ALL
SPRITE LOAD "two.spr", 63, 1
RAY SPRITE 3, 64, 1, 1
PRINT RAY(SPRITES)
