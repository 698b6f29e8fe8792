' A function is taken only as it is spelt: map$(1) and map%(1) are arrays
' even though MAP( is a function, as the firmware's tokeniser sees them
' (splib's map.inc names its string arrays map$()); MM.INFO$( is MM.INFO('s
' other spelling
DIM map$(3)
map$(1) = "7"
PRINT VAL(map$(1)); BOUND(map$(), 0)
SUB show(map$())
  PRINT map$(1)
END SUB
SUB ints
  LOCAL map%(3)
  map%(2) = 9
  PRINT map%(2)
END SUB
show map$()
ints
PRINT MM.INFO$(DEVICE) = MM.INFO(DEVICE)
