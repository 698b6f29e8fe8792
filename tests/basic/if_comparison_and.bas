k$ = "5"
IF k$ >= "0" AND k$ <= "9" THEN PRINT "digit"
