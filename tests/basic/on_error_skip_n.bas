ON ERROR SKIP 3
a = 1 / 0
b = 1 / 0
PRINT "mid"
c = 1 / 0
