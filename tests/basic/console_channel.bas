' the console is one stream: INPUT, INKEY$, INPUT$(n, #0) and EOF(#0)
' read the same typed keys in order; INPUT$ and INKEY$ never wait
INPUT a
PRINT a * 2
PRINT INKEY$;
PRINT EOF(#0)
PRINT INPUT$(3, #0)
PRINT INPUT$(10, #0)
PRINT LEN(INPUT$(2, #0)); LEN(INKEY$); EOF(#0)
