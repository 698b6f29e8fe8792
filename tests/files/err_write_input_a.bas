' writing to a file opened for INPUT on A: (littlefs: a failed write)
OPEN "A:/f" FOR OUTPUT AS #1
CLOSE #1
OPEN "A:/f" FOR INPUT AS #1
PRINT #1, "x"
