Type Point
  x As INTEGER
End Type
Sub Show(pt As Point)
  Print pt.x
End Sub
Dim n%
Show n%
