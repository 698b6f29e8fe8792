' a file OPEN without FOR is taken for a serial port
OPEN "x.txt" AS #1
