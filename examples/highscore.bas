' highscore.bas - a high-score table kept in a file on B: (the program's
' folder): the five best scores survive from run to run in scores.txt.
' Type your name and your score; the table is read, the new entry put in
' its place, and the table written back and shown.
'   raymite examples/highscore.bas            (asks at the console)
'   printf 'ANN\n420\n' | raymite examples/highscore.bas
CONST KEEP = 5
CONST TABLE$ = "B:/scores.txt"
DIM nm$(KEEP + 1), sc%(KEEP + 1)
n% = 0

' read the table: one "name,score" line per entry, best first
IF MM.INFO(EXISTS FILE TABLE$) = 1 THEN
  OPEN TABLE$ FOR INPUT AS #1
  DO WHILE NOT EOF(#1) AND n% < KEEP
    INPUT #1, a$, s%
    n% = n% + 1
    nm$(n%) = a$
    sc%(n%) = s%
  LOOP
  CLOSE #1
ENDIF

INPUT "Your name"; who$
INPUT "Your score"; pts%

' the new entry goes below every score that is as good or better
i% = n% + 1
DO WHILE i% > 1
  IF sc%(i% - 1) >= pts% THEN EXIT DO
  nm$(i%) = nm$(i% - 1)
  sc%(i%) = sc%(i% - 1)
  i% = i% - 1
LOOP
nm$(i%) = who$
sc%(i%) = pts%
IF n% < KEEP THEN n% = n% + 1

' write it back: a new file each time, closed before it is shown
OPEN TABLE$ FOR OUTPUT AS #1
FOR k% = 1 TO n%
  PRINT #1, nm$(k%); ","; sc%(k%)
NEXT
CLOSE #1

PRINT "HIGH SCORES"
FOR k% = 1 TO n%
  PRINT k%; ". "; nm$(k%); TAB(16); sc%(k%)
NEXT
IF i% <= KEEP THEN PRINT "You are number"; i% ELSE PRINT "Not in the table this time"
