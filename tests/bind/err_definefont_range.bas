' a font number outside 1 to 16
DefineFont #17
  02410404 F99F9669
End DefineFont
