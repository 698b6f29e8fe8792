' LINE INPUT: the whole line, commas and quotes included; a prompt is any
' string expression, printed without "? "; a CR-ended line swallows the LF
' after it
LINE INPUT "Say: ", s$
PRINT "[" + s$ + "]"
LINE INPUT s$
PRINT "[" + s$ + "]"
p$ = "P>"
LINE INPUT p$ + p$; s$
PRINT "[" + s$ + "]"
