Type A
  x As INTEGER
End Type
Type B
  x As INTEGER
End Type
Dim a As A, b As B
Print "ok"
a = b
