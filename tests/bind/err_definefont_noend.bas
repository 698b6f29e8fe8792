' a DEFINEFONT block needs its END DEFINEFONT
PRINT "never"
DefineFont #10
  02410404 F99F9669
' the program ends here
