' ON PS2 target: the routine runs for every PS/2 keyboard event (a press,
' a release), where MM.INFO(PS2) reads the event's set-2 code; ON PS2 0
' turns it off; errors as ON KEY's
ON PS2 0
PRINT "off ok"
ON ERROR SKIP : ON PS2 nosuch : PRINT MM.ERRMSG$
ON ERROR SKIP : ON PS2 : PRINT MM.ERRMSG$
ON ERROR SKIP : ON PS2 kb, 1 : PRINT MM.ERRMSG$
ON PS2 kb
DO : PAUSE 10 : LOOP UNTIL n >= 4
ON PS2 0
PAUSE 1000
PRINT "events"; n
END
SUB kb
  PRINT HEX$(MM.INFO(PS2)) : n = n + 1
END SUB
