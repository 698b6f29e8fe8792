' a file number that is already open
OPEN "x" FOR OUTPUT AS #1
OPEN "y" FOR OUTPUT AS #1
