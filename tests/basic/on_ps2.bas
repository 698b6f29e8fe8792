' ON PS2: off is accepted, a routine needs a PS/2 keyboard on the device's pins
ON PS2 0
PRINT "off ok"
ON ERROR SKIP : ON PS2 nosuch : PRINT MM.ERRMSG$
ON ERROR SKIP : ON PS2 kb : PRINT MM.ERRMSG$
ON ERROR SKIP : ON PS2 : PRINT MM.ERRMSG$
ON ERROR SKIP : ON PS2 kb, 1 : PRINT MM.ERRMSG$
SUB kb
END SUB
