FUNCTION ev(n)
  IF n = 0 THEN ev = 1 ELSE ev = od(n - 1)
END FUNCTION
FUNCTION od(n)
  IF n = 0 THEN od = 0 ELSE od = ev(n - 1)
END FUNCTION
PRINT ev(10); od(7); ev(7)
