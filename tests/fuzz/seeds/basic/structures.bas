Type Point
  x As INTEGER
  y As FLOAT
End Type
Type Shape
  name As STRING LENGTH 6
  pts(3) As Point
  c As INTEGER : k As INTEGER
End Type
Dim s(2) As Shape, p As Point = (1, 2.5)
s(1).pts(2) = p : s(1).pts(2).x = s(1).pts(2).x + 1 : s(2).name = "ab"
Function mk(a) As Point
  mk.x = a : mk.y = a / 2
End Function
Sub twice(q As Point, v() As Shape)
  q.x = q.x * 2 : v(0).c = q.x
End Sub
p = mk(7) : twice p, s()
Struct Sort s().name, 5
Struct Print s(0)
Dim f(3) As Point
Math Scale f().y, 2, f().y
Print Struct(FIND s().c, 14); Struct(SIZEOF "shape"); Struct(OFFSET "Shape", "c"); s(0).c
