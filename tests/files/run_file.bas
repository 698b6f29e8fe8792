' RUN "file" in a program: the new program starts fresh
x = 5
OPEN "log.txt" FOR OUTPUT AS #2
PRINT #2, "from run_file"
PRINT "before"
RUN "next", "arg"
PRINT "not reached"
