' INC var, amount: the amount may end at a stray ')', as the firmware
' evaluates it with nothing after it checked (splib writes
' `Inc x%, Choice(l%, 1, -1))`)
x% = 10 : l% = 0
INC x%, CHOICE(l%, 1, -1))
PRINT x%
INC x%, 5) + 100
PRINT x%
s$ = "a" : INC s$, "b")
PRINT s$
