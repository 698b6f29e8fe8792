Type A
  v(3) As INTEGER
End Type
Dim a As A
Print a.v
