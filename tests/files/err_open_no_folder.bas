' OPEN FOR OUTPUT in a folder that is not there
OPEN "nodir/x.txt" FOR OUTPUT AS #1
