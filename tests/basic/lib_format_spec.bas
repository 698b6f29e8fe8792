' FORMAT$: %e / %g with the default precision 4 (manual; firmware 6.03
' code), flags, width, literal text, and the firmware's format checks
PRINT FORMAT$(1000000, "%e")
PRINT FORMAT$(1000000, "%.6e")
PRINT FORMAT$(1000000)
PRINT FORMAT$(123456, "%g"); " "; FORMAT$(0.0001234, "%g"); " "; FORMAT$(12, "%g")
PRINT "["; FORMAT$(3.14159, "%10.2f"); "]["; FORMAT$(3.14159, "%-10.2f"); "]["; FORMAT$(-3.14159, "%010.2f"); "]"
PRINT FORMAT$(2.5, "% f"); FORMAT$(2.5, "%+.1E"); " "; FORMAT$(1234567, "%G")
PRINT FORMAT$(7, "%lf"); " "; FORMAT$(99.5, "Total: %.0f units")
ON ERROR SKIP
PRINT FORMAT$(1, "%F")
PRINT MM.ERRMSG$
ON ERROR SKIP
PRINT FORMAT$(1, "%#f")
PRINT MM.ERRMSG$
ON ERROR SKIP
PRINT FORMAT$(1, "%5")
PRINT MM.ERRMSG$
