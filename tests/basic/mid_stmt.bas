s$ = "abcdef"
MID$(s$, 2) = "XY"
PRINT s$
MID$(s$, 1, 2) = "12345"
PRINT s$
MID$(s$, 3, 4) = ""
PRINT s$
MID$(s$, 5) = "toolong"
