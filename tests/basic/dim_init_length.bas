' DIM ... LENGTH n = value: LENGTH ends at the "=" (the firmware cuts the
' variable's text there); after a scalar's value the rest of its text is
' ignored, as the firmware's SetValue result is, so the LENGTH in
' DIM STRING s$ = "L" LENGTH 1 does not apply (s$ keeps 255 bytes)
DIM STRING a$ LENGTH 3 = "Lxy"
PRINT a$; LEN(a$)
Dim string b$="L"     LENGTH 1, c$ = "x"
PRINT b$; c$
b$ = "abcdef": PRINT b$
DIM INTEGER n = 1 + 2 AND 7, m = 4
PRINT n; m
DIM STRING d$ LENGTH 2 = "abc"
