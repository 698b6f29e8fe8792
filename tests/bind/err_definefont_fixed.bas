' fonts 1, 6 and 7 cannot be redefined (font 6 borrows font 1's glyphs)
PRINT "never"
DefineFont #7
  02410404 F99F9669
End DefineFont
