x = 0
PRINT CHOICE(1, "yes", "no"); CHOICE(0, "yes", "no")
PRINT CHOICE(1, 10, 1 / x); CHOICE(x, 1 / x, 20)
