' SPRITE LOAD appends .spr to a name without an extension (firmware loadsprite)
SPRITE LOAD "two"
PRINT "loaded"
