FOR s$ = 1 TO 2
