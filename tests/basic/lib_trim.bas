' TRIM$ (firmware 6.03 code: default mask " ", default side L)
PRINT "[" + TRIM$("  ab  ") + "]"
PRINT "[" + TRIM$("  ab  ", " ", B) + "]"
PRINT "[" + TRIM$("  ab  ", , R) + "]"
PRINT "[" + TRIM$("xyxabcyx", "xy", "B") + "]"
PRINT "[" + TRIM$("xxabxx", "x", "R") + "]"
PRINT "[" + TRIM$("aaaa", "a", B) + "]"
PRINT "[" + TRIM$("", " ", B) + "]"
ON ERROR SKIP
PRINT TRIM$("ab", " ", Q)
PRINT MM.ERRMSG$
ON ERROR SKIP
PRINT TRIM$("ab", " ", "x")
PRINT MM.ERRMSG$
