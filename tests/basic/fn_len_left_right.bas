s$ = "Hello"
PRINT LEN(s$); LEFT$(s$, 2); RIGHT$(s$, 2); LEFT$(s$, 10); "|"; LEFT$(s$, 0); "|"; RIGHT$(s$, 9)
