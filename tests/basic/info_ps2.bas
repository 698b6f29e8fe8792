' MM.INFO(PS2) / MM.PS2: the last PS/2 event in scan code set 2, as the
' PS/2-keyboard editions report it: make code on press, &HF000 + code on
' release, &HE000 / &HE0F000 + code for the E0 (extended) keys.
' Expected values from the set-2 table: a 1C, UP E0 75, F1 05, s 1B,
' ESC 76, SPACE 29, F7 83, DELETE E0 71.
Print Hex$(MM.Info(PS2)); " "; Hex$(MM.PS2)
Do
  v = MM.Info(PS2)
  If v <> last Then Print Hex$(v) : last = v
Loop Until Timer > 3000
Print Hex$(MM.PS2)
