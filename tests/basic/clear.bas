' CLEAR deletes every variable (arrays and constants too); inside a SUB it
' is an error
DIM a(2) = (1, 2, 3)
CONST k = 5
s$ = "text"
CLEAR
PRINT s$; "|"; k
DIM a(1)
PRINT BOUND(a())
SUB t
  CLEAR
END SUB
t
