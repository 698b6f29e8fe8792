SUB app(s$)
  s$ = s$ + "!"
END SUB
t$ = "hi"
app t$
PRINT t$
