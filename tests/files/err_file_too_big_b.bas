' a write past the file-size limit (ulimit -f) on B:
OPEN "big.txt" FOR OUTPUT AS #1
FOR i = 1 TO 1000 : PRINT #1, STRING$(100, "x") : NEXT
