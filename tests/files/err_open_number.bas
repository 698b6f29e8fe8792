' file numbers are 1 to 10
OPEN "x" FOR OUTPUT AS #11
