LET a = 2: LET b$ = "x": PRINT a; b$
