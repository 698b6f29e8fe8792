' a program that stops with an error: what it wrote is on disk
OPEN "log.txt" FOR OUTPUT AS #1
PRINT #1, "written before the error"
ERROR "stop"
