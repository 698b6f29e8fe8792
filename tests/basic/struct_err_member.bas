Type Point
  x As INTEGER
End Type
Dim p As Point
p.z = 1
