' INPUT splits the line at commas: blanks before a field are skipped and
' after an unquoted one trimmed; a quoted field keeps its commas and the
' rest up to the next comma is dropped; numbers convert as C's strtoll
' (integers) and atof (floats); missing fields give "" and 0
INPUT a$, b$, c%
PRINT "[" + a$ + "][" + b$ + "]"; c%
INPUT d%, e!, f$
PRINT d%; e!; "[" + f$ + "]"
INPUT g$; h
PRINT "[" + g$ + "]"; h
INPUT "", k
PRINT k
