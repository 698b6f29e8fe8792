' PRINT # to a file number that is not open
PRINT #2, "x"
