10 x = 1
20 IF x = 1 THEN 40
30 PRINT "no"
40 PRINT "forty"
50 IF x = 2 THEN 30 ELSE 70
60 PRINT "no"
70 PRINT "seventy"
