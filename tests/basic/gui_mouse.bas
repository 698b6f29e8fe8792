' GUI controls driven by the mouse (key script): the manual's rules -
' a BUTTON is 1 while held and 0 after, a CHECKBOX and a SWITCH toggle,
' RADIO buttons exclude each other inside a FRAME (#6 outside it stays on), the down routine sees
' TOUCH(REF) and the touch point, the up routine TOUCH(LASTREF) and LASTX.
MODE 2
GUI INTERRUPT Down, Up
GUI BUTTON #1, "OK", 10, 10, 80, 40, RGB(WHITE), RGB(BLUE)
GUI CHECKBOX #3, "Check", 10, 60, 20, RGB(RED)
GUI FRAME #9, "Group", 100, 80, 200, 100, RGB(WHITE)
GUI RADIO #4, "A", 120, 110, 10, RGB(GREEN)
GUI RADIO #5, "B", 120, 140, 10
GUI RADIO #6, "C", 20, 200, 10
GUI SWITCH #2, "GO", 200, 10, 80, 40
CtrlVal(#6) = 1
CtrlVal(#4) = 1
PRINT "start"; CtrlVal(#1); CtrlVal(#3); CtrlVal(#4); CtrlVal(#5); CtrlVal(#6); CtrlVal(#2)
held = -1
DO
  IF Touch(DOWN) AND held < 0 THEN held = CtrlVal(#1)
  IF TIMER > 3000 THEN EXIT DO
LOOP
PRINT "held button"; held
PRINT "end"; CtrlVal(#1); CtrlVal(#3); CtrlVal(#4); CtrlVal(#5); CtrlVal(#6); CtrlVal(#2)
PRINT Touch(REF); Touch(LASTREF); Touch(LASTX); Touch(LASTY); Touch(X); Touch(UP)
SUB Down
  PRINT "down"; Touch(REF); Touch(X); Touch(Y); Touch(DOWN)
END SUB
SUB Up
  PRINT "up"; Touch(REF); Touch(LASTREF); Touch(LASTX); Touch(LASTY)
END SUB
