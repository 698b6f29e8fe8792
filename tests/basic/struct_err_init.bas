Type Point
  x As INTEGER
  y As INTEGER
End Type
Dim p As Point = (1)
