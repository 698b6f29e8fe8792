PRINT FORMAT$(45); " "; FORMAT$(PI); " ["; FORMAT$(PI, "%8.3f"); "]"
PRINT FORMAT$(1234.5678, "v=%.2f!"); " "; FORMAT$(0.000123, "%e"); " "; FORMAT$(-3, "%+05.1f"); " "; FORMAT$(2, "%-4g"); "|"
