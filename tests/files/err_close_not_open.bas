' CLOSE of a file number that is not open
CLOSE #3
