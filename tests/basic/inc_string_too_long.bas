s$ = SPACE$(250)
INC s$, "123456"
