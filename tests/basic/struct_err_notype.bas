Type Line
  a As Point
End Type
