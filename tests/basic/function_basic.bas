FUNCTION sq(x)
  sq = x * x
END FUNCTION
FUNCTION cat$(a$, b$)
  cat$ = a$ + b$
END FUNCTION
FUNCTION five%()
  five% = 5
END FUNCTION
PRINT sq(3); cat$("a", "b"); five%()
PRINT sq(sq(2)) + 1
