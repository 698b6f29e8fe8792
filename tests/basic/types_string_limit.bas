s$ = STRING$(255, "a")
PRINT LEN(s$)
t$ = s$ + "b"
