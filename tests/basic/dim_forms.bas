DIM INTEGER a, b(2)
DIM c AS INTEGER, s AS STRING
DIM d%, t$
DIM AS FLOAT e
a = 1.6: c = 2.4: d% = 3: e = 1.5
s = "x": t$ = "y"
b(2) = 9
PRINT a; c; d%; e; s; t$; b(2)
