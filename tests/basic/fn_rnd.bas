FOR i = 1 TO 1000
  r = RND
  IF r < 0 OR r >= 1 THEN PRINT "bad"
  s = s + r
NEXT
PRINT s > 400 AND s < 600
r = RND(5): r = RND()
RANDOMIZE 7
a = RND
RANDOMIZE 7
b = RND
PRINT a = b; a <> RND
