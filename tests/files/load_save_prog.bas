' LOAD and SAVE of a program inside a program run from the command line:
' SAVE f$ writes the program in memory (the one running), LOAD f$ is
' refused in a program, LOAD f$, R runs f$
SAVE "copy"
PRINT MM.INFO(FILESIZE "copy.bas") = MM.INFO(FILESIZE "load_save_prog.bas")
ON ERROR SKIP
LOAD "next"
PRINT MM.ERRMSG$
ON ERROR SKIP
LOAD "next", X
PRINT MM.ERRMSG$
LOAD "next", R
PRINT "not here"
