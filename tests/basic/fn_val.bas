PRINT VAL("12"); VAL("12abc"); VAL("1.5"); VAL("1e3"); VAL("&HFF"); VAL(" -7"); VAL("abc"); VAL("&B101")
a% = VAL("12") / 8
PRINT a%; VAL("inf"); VAL("0x1A")
