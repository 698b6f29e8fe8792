' OPTION names the firmware's cmd_option sorts: device configuration is
' "Invalid in a program" (it tests CurrentLinePtr first; every name after
' its SDCARD test and any unknown name too), options a program may set
' that need the device say so, speed / logging switches raymite has no
' counterpart for say that; NOCHECK ON stops the interrupt checks between
' statements (interrupts still run in PAUSE), NOCHECK OFF restores them
SUB try(o$)
  ON ERROR SKIP
  EXECUTE "OPTION " + o$
  PRINT o$; ": "; MM.ERRMSG$
END SUB
try "CPUSPEED 252000"
try "RESOLUTION 640x480"
try "AUDIO GP0, GP1"
try "SDCARD GP22"
try "SYSTEM SPI GP18, GP19, GP16"
try "LCDPANEL CONSOLE"
try "KEYBOARD US"
try "GUI CONTROLS 20"
try "NOSUCH 1"
try "KEYBOARD REPEAT 500, 50"
try "HEARTBEAT OFF"
try "VCC 3.3"
try "PICO ON"
try "WIFI " + CHR$(34) + "net" + CHR$(34)
try "PROFILING ON"
try "MILLISECONDS ON"
try "DEFAULT COLOURS RED, BLACK"
try "LEGACY ON"
try "PLATFORM " + CHR$(34) + "GameMite" + CHR$(34)
n = 0 : t = 0
SETTICK 5, tk
OPTION NOCHECK ON
FOR i = 1 TO 5000 : n = n + 1 : NEXT
PRINT "nocheck ticks"; t
OPTION NOCHECK OFF
FOR i = 1 TO 5000 : n = n + 1 : NEXT
PRINT "checked ticks"; t > 0
SETTICK 0, tk
END
SUB tk
  t = t + 1
END SUB
