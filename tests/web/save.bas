' tests/web/save.bas - writes a high score into the program's folder
OPEN "score.txt" FOR OUTPUT AS #1
PRINT #1, "high score 4711"
CLOSE #1
PRINT "saved"
