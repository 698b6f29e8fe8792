' LOC of a file number that is not open
PRINT LOC(#5)
