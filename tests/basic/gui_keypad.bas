' NUMBERBOX and TEXTBOX keypads (Advanced Graphics manual), key places
' worked by hand from its sizing: in MODE 2 (320 x 240) the number pad's
' keys are 56 pixels square, 5 apart, bottom right (the box is top left):
' columns from x 142, 203, 264, rows from y 184 (Alt 0 Ent), 123 (1 2 3),
' 62 (4 5 6), 1 (7 8 9). Typed: 1 2 Alt . 5 Ent = 12.5 (Alt falls back to
' digits after the point). The keyboard's keys are 27 x 38, 2 apart, in the
' top half (the box is in the bottom half): rows from y 0 (Q..Del), 40
' (Can A..L shift), 80 (&12 Z..M . [ ] Ent), columns from x 2, 31, 60 ...
' Typed: H, shift, i, Ent = "Hi". The down routine runs when a box is
' touched, the up routine when Ent is released (TOUCH(LASTREF) the box);
' key presses call neither. While a keypad is up CTRLVAL reads the old value.
MODE 2
GUI INTERRUPT Down, Up
GUI NUMBERBOX #1, 10, 10, 100, 30, RGB(WHITE), RGB(BLUE)
GUI TEXTBOX #2, 10, 150, 100, 30
CTRLVAL(#1) = 7
CTRLVAL(#2) = "##name"
PRINT CTRLVAL(#1); " ["; CTRLVAL(#2); "]"
DO
  IF TIMER > 1000 AND shown = 0 THEN shown = 1 : PRINT "typing"; CTRLVAL(#1)
LOOP UNTIL TIMER > 3000
PRINT CTRLVAL(#1); " ["; CTRLVAL(#2); "]"
SUB Down
  PRINT "down"; TOUCH(REF)
END SUB
SUB Up
  PRINT "up"; TOUCH(LASTREF)
END SUB
