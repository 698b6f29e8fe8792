' GUI bad input: the firmware's messages (GUI.c's GetCtrlParams, cmd_gui,
' fun_ctrlval, cmd_ctrlval, fun_msgbox; getint's range text), one each.
MODE 2
DIM n(3), m$(2, 2), a$(3)
SUB T(cmd$)
  ON ERROR SKIP 1
  EXECUTE cmd$
  PRINT cmd$; " -> "; MM.ERRMSG$
END SUB
T "GUI BUTTON #0, " + CHR$(34) + "a" + CHR$(34) + ", 1, 1"
T "GUI BUTTON #201, " + CHR$(34) + "a" + CHR$(34) + ", 1, 1"
T "GUI BUTTON #1, " + CHR$(34) + "a" + CHR$(34)
T "GUI BUTTON #1, " + CHR$(34) + "a" + CHR$(34) + ", 1, 1, 10, 10, 0, 0, 5"
T "GUI BUTTON #1, 5, 1, 1"
T "GUI BUTTON #1, " + CHR$(34) + "a" + CHR$(34) + ", 1, 1, 3"
T "GUI BUTTON #1, " + CHR$(34) + "a" + CHR$(34) + ", 1, 1, 10, 10, -1"
T "GUI BUTTON #1, " + CHR$(34) + "a" + CHR$(34) + ", 641, 1"
T "GUI BUTTON #1, " + CHR$(34) + "a" + CHR$(34) + ", 1, 481"
T "GUI BUTTON #1, " + CHR$(34) + "a" + CHR$(34) + ", 1, 1"
T "GUI BUTTON #1, " + CHR$(34) + "b" + CHR$(34) + ", 1, 1"
T "GUI AREA #2, 1, 1, 10, 10, 5"
T "GUI CAPTION #3, " + CHR$(34) + "x" + CHR$(34) + ", 10, 10, " + CHR$(34) + "Q" + CHR$(34)
T "GUI CAPTION #3, " + CHR$(34) + "x" + CHR$(34) + ", 10, 10, LT, 0, -2"
T "GUI DELETE #3"
T "GUI HIDE"
T "GUI SHOW #7"
T "GUI FCOLOUR RGB(RED)"
T "GUI BCOLOUR RGB(RED), #9"
T "GUI SETUP 33"
T "GUI PAGE 0"
T "GUI INTERRUPT a, b, c"
T "GUI INTERRUPT nosuch"
T "GUI BEEP 3"
T "GUI FORMATBOX #4, DATE9, 1, 1"
T "GUI CLICK 1"
T "GUI CLICK 1, 2, 3"
T "GUI CLICK 320, 1"
T "GUI CLICK PIN 5"
T "GUI LISTBOX #4, q, 1, 1"
T "GUI LISTBOX #4, n(), 1, 1"
T "GUI LISTBOX #4, m$(), 1, 1"
T "GUI LISTBOX #4, a$(), 1, 1, 50, 20, 0, 0, 101"
T "GUI BITMAP 1, 1"
T "GUI BITMAP 1, 1, 1.5"
T "GUI BITMAP 1, 1, &HFF, 9, 8"
T "GUI BITMAP 1, 1, " + CHR$(34) + "ab" + CHR$(34) + ", 4, 5"
T "GUI BITMAP 1, 1, 1, , , 16"
T "GUI BITMAP 1, 1, 1, , , , , -2"
T "GUI CURSOR ON"
T "PRINT CTRLVAL(#4)"
T "PRINT CTRLVAL(#0)"
T "PRINT CTRLVAL(#202)"
T "CTRLVAL(#4) = 1"
T "CTRLVAL(#1) 1"
T "CTRLVAL(#1) = " + CHR$(34) + "x" + CHR$(34)
T "PRINT TOUCH(Q)"
T "PRINT TOUCH(SWL)"
T "PRINT MSGBOX(" + CHR$(34) + "a" + CHR$(34) + ")"
T "PRINT MSGBOX(1, 2)"
T "PRINT MSGBOX(" + CHR$(34) + "m" + CHR$(34) + ",a$,a$,a$,a$,a$)"
PRINT CTRLVAL(#201)
