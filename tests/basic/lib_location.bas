' LOCATION date$, lat, long [, lst]: the local sidereal time in hours;
' expected values from tests/basic/oracle/location.py (Meeus 12.4 on the
' Julian date of python's calendar; 1987-04-10 19:21:00 UT is Meeus'
' example 12.b, 8h34m57.0896s = 8.582525 h)
LOCATION "25/12/2025 22:30:00", -33.86, 151.21, s : PRINT FORMAT$(s, "%.6f")
LOCATION "1987-04-10 19:21:00", 51.5, 0, s : PRINT FORMAT$(s, "%.6f")
LOCATION "01/01/00 12:00:00", 51.5, -0.1278, s : PRINT FORMAT$(s, "%.6f")
LOCATION "2024/06/30 03:05:09", 37.77, -122.42, s : PRINT FORMAT$(s, "%.6f")
LOCATION "28-02-2031 00:00:59", 0, 180, s : PRINT FORMAT$(s, "%.6f")
LOCATION "28-02-2031 00:00:59", 0, 180
PRINT "no output ok"
SUB try(c$)
  ON ERROR SKIP
  EXECUTE c$
  PRINT MM.ERRMSG$
END SUB
q$ = CHR$(34)
try "LOCATION " + q$ + "31/13/2025 10:00:00" + q$ + ", 0, 0"
try "LOCATION " + q$ + "31/12/1901 10:00:00" + q$ + ", 0, 0"
try "LOCATION " + q$ + "31/12/2025 24:00:00" + q$ + ", 0, 0"
try "LOCATION " + q$ + "31/12/2025 10:00" + q$ + ", 0, 0"
try "LOCATION " + q$ + "31/12/2025 10:00:00" + q$ + ", 91, 0"
try "LOCATION " + q$ + "31/12/2025 10:00:00" + q$ + ", 0, -181"
try "LOCATION " + q$ + "31/12/2025 10:00:00" + q$ + ", 0"
DIM INTEGER k
try "LOCATION " + q$ + "31/12/2025 10:00:00" + q$ + ", 0, 0, k"
