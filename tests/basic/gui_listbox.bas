' LISTBOX (GUI_LISTBOX_SLIDER_User_Manual.md): a tap opens the pop-up
' below the control (rows as tall as the control: 26; 5 rows of 12 items,
' so arrows above and below: y 56..238, the down arrow from 212); holding
' the down arrow scrolls one row, then again after 500 ms and every 100 ms
' (700 ms: 3 rows); a tap on the first row shown then picks item 3 and
' closes the list, which calls the up routine (TOUCH(LASTREF) = 1).
' GUI LISTBOX CANCEL closes it without a change and without the routine.
' CTRLVAL(#1) = n is limited to the list; the array is read live.
MODE 2
DIM f$(11) LENGTH 16
FOR i = 0 TO 11 : f$(i) = "Item" + STR$(i) : NEXT
GUI INTERRUPT Down, Up
GUI LISTBOX #1, f$(), 40, 30, 200, 26, RGB(WHITE), RGB(BLUE), 5
PRINT CTRLVAL(#1)
DO : LOOP UNTIL TIMER > 2500
PRINT "picked"; CTRLVAL(#1); " "; f$(CTRLVAL(#1))
DO : LOOP UNTIL TIMER > 4000
GUI LISTBOX CANCEL
PRINT "cancelled"; CTRLVAL(#1)
CTRLVAL(#1) = 99
PRINT CTRLVAL(#1)
CTRLVAL(#1) = -5
PRINT CTRLVAL(#1)
SUB Down
  PRINT "down"; TOUCH(REF)
END SUB
SUB Up
  PRINT "up"; TOUCH(LASTREF)
END SUB
