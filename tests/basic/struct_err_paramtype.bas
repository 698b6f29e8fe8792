Type A
  x As INTEGER
End Type
Type B
  x As INTEGER
End Type
Sub Show(v As A)
End Sub
Dim b As B
Show b
