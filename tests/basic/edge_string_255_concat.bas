a$ = STRING$(200, "a"): b$ = STRING$(55, "b")
c$ = a$ + b$
PRINT LEN(c$); RIGHT$(c$, 3)
