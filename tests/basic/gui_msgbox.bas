' MSGBOX returns the number of the button clicked. In MODE 2 (font 7,
' 6 x 8) MSGBOX("Hi~there", "YES", "NO") is 96 pixels wide round the
' screen's centre, buttons 30 wide at x 124..154 and 166..196, rows
' 126..142 (the manual's sizing rules worked by hand: 4 cells of margin,
' buttons 2 cells wider than the longest caption, 2 cells apart). The
' first click (on GUI BUTTON #1, dimmed under the box) and a click
' between the buttons do nothing.
MODE 2
GUI BUTTON #1, "B", 10, 10, 40, 20
r = MSGBOX("Hi~there", "YES", "NO")
PRINT "r="; r; CTRLVAL(#1)
r = MSGBOX("One", "OK")
PRINT "r="; r
