Type A
  v(3) As INTEGER
End Type
Dim a As A
a.v(3) = 1
a.v(4) = 1
