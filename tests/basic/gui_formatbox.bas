' FORMATBOX DATE1 (dd/mm/yy, Advanced Graphics manual): the number pad's
' keys as for NUMBERBOX (MODE 2: 56 x 56, 5 apart; "0" at x 203..259,
' y 184..240; "<<<" left of it, Can right; 1 2 3 / 4 5 6 / 7 8 9 above).
' Only digits that fit are taken: after "0" the day's second digit is 1-9.
' The separator "/" is typed with the digit before it, <<< takes both
' back, Can restores the old text; the last digit closes the pad. Each
' close is a release that calls the up routine; key presses call nothing.
MODE 2
GUI INTERRUPT Down, Up
GUI FORMATBOX #1, DATE1, 10, 10, 150, 30, RGB(WHITE), RGB(BLUE)
DO : LOOP UNTIL TIMER > 1600
PRINT "cancelled ["; CTRLVAL(#1); "]"
DO : LOOP UNTIL TIMER > 3500
PRINT "["; CTRLVAL(#1); "]"
CTRLVAL(#1) = "##dd/mm/yy"
GUI FORMATBOX CANCEL
PRINT "["; CTRLVAL(#1); "]"
SUB Down
  PRINT "down"; TOUCH(REF)
END SUB
SUB Up
  PRINT "up"; TOUCH(LASTREF)
END SUB
