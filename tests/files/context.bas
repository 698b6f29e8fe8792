' SAVE CONTEXT [CLEAR] keeps the global variables and constants in
' A:/.vars (whatever drive is current); LOAD CONTEXT [KEEP] puts them back
' in place of the program's, removing the file unless KEEP
a = 1.5 : b% = -7 : c$ = "hi"
DIM d%(2, 1) : d%(2, 1) = 21 : d%(0, 0) = 1
DIM s$(1) LENGTH 5 : s$(1) = "abcde"
CONST k = 99
SAVE CONTEXT CLEAR
PRINT MM.INFO(EXISTS FILE "A:/.vars"); " ["; c$; "]"; b%
LOAD CONTEXT KEEP
PRINT a; b%; " "; c$; d%(2, 1); d%(0, 0); " "; s$(1); k
a = 2 : e = 5
SAVE CONTEXT
a = 3
LOAD CONTEXT
PRINT a; e; MM.INFO(EXISTS FILE "A:/.vars")
ON ERROR SKIP
LOAD CONTEXT
PRINT MM.ERRMSG$
ON ERROR SKIP
LOAD CONTEXT FOREVER
PRINT MM.ERRMSG$
SUB inside
  LOAD CONTEXT
END SUB
ON ERROR SKIP
inside
PRINT MM.ERRMSG$
SAVE PERSISTENT 12345678901
PRINT MM.PERSISTENT; MM.INFO(PERSISTENT)
