' files still open at the end of the program are flushed and closed
OPEN "a.txt" FOR OUTPUT AS #1
OPEN "A:/b.txt" FOR OUTPUT AS #10
PRINT #1, "one"
PRINT #10, "two"
