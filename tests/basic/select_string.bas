k$ = "W"
SELECT CASE k$
  CASE "A"
  CASE "W": PRINT "walk"
  CASE ELSE: PRINT "other"
END SELECT
SELECT CASE "m"
  CASE "a" TO "l": PRINT "first"
  CASE "m" TO "z": PRINT "second"
END SELECT
SELECT CASE "q"
  CASE "x"
    PRINT "no"
END SELECT
PRINT "end"
