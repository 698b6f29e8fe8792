' INKEY$ with the firmware's codes: arrows 128-131, ESC 27, F1 145, F12
' 156, Enter 13, Backspace 8, Tab 9, Space 32, letters as typed; "" when
' nothing is queued (keys scripted one a tick from tick 1)
DIM k$, n
PRINT LEN(INKEY$)
DO WHILE n < 13
  k$ = INKEY$
  IF k$ <> "" THEN PRINT ASC(k$); : n = n + 1
LOOP
PRINT
