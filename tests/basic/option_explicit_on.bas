' OPTION EXPLICIT ON: the firmware takes OPTION EXPLICIT and ignores the
' rest of the line; undeclared variables are then errors
OPTION EXPLICIT ON
DIM a = 1
PRINT a
b = 2
