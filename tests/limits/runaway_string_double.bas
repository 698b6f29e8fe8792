' Doubling a string, a LENGTH-limited string and an array element: each
' stops with String too long (trapped here) and keeps its last good value;
' then the same, untrapped.
s$ = "ab"
ON ERROR IGNORE
DO WHILE LEN(s$) < 1000 AND MM.ERRNO = 0
  s$ = s$ + s$
LOOP
PRINT LEN(s$); " "; MM.ERRMSG$
ON ERROR ABORT
DIM t$ LENGTH 10
ON ERROR SKIP
t$ = "0123456789" + "x"
PRINT LEN(t$); " "; MM.ERRMSG$
DIM u$(2) LENGTH 5
u$(1) = "abcde"
ON ERROR SKIP
u$(1) = u$(1) + u$(1)
PRINT u$(1); " "; MM.ERRMSG$
s$ = STRING$(255, "y")
s$ = s$ + "z"
