' A bracketed SUB call followed by ';' or ')' ends at its ')': the firmware's
' argument splitter stops a bracketed list there and ignores the rest
' (sptools' unit tests write `assert_int_equals(a, b);`)
SUB eq(a%, b%)
  PRINT a% + b%
END SUB
eq(1, 2);
eq(3, 4); : PRINT "next"
eq (5, 6)
eq(7, 8))
