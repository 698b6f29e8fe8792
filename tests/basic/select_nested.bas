a = 1: b = 2
SELECT CASE a
  CASE 1
    SELECT CASE b
      CASE 1: PRINT "1-1"
      CASE 2: PRINT "1-2"
    END SELECT
    PRINT "after inner"
  CASE 2
    PRINT "2"
END SELECT
