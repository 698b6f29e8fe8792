' tests/web/load.bas - reads the high score save.bas wrote (after a reload)
DIM s$
OPEN "score.txt" FOR INPUT AS #1
LINE INPUT #1, s$
CLOSE #1
PRINT "read: "; s$
