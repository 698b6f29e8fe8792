' ON ERROR IGNORE over an endless recursion: the call that is one too many
' is abandoned, every level returns, the program goes on and ends.
ON ERROR IGNORE
SUB Deeper(n)
  depth = n
  Deeper n + 1
END SUB
Deeper 1
PRINT "back at the top after"; depth; " levels: "; MM.ERRMSG$
