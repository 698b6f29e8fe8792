' nested types, array members, SUB/FUNCTION parameters, LOCAL and STATIC
Type Point
  x As INTEGER
  y As INTEGER
End Type
Type Box
  topLeft As Point
  bottomRight As Point
End Type
Type Scene
  boundary As Box
  name As STRING LENGTH 20
End Type
Type Polygon
  vertices(9) As Point
  color As INTEGER
End Type
Type InnerType
  values(9) As FLOAT
End Type
Type OuterType
  items(5) As InnerType
End Type
Dim s As Scene
s.boundary.topLeft.x = 3
s.boundary.bottomRight.x = 640
s.name = "Main"
Print s.boundary.topLeft.x; s.boundary.bottomRight.x; " "; s.name
Dim sh As Polygon
sh.vertices(1).x = 100 : sh.vertices(1).y = 50 : sh.color = 255
Print sh.vertices(1).x; sh.vertices(1).y; sh.vertices(0).x; sh.color
Dim d(3) As OuterType
d(2).items(1).values(4) = 3.14159
Print d(2).items(1).values(4); d(2).items(1).values(3)
Sub DoublePoint(pt As Point)
  pt.x = pt.x * 2
  pt.y = pt.y * 2
End Sub
Function Dist(pt As Point) As FLOAT
  Dist = Sqr(pt.x * pt.x + pt.y * pt.y)
End Function
Function MakePoint(x%, y%) As Point
  MakePoint.x = x%
  MakePoint.y = y%
End Function
Sub SumAll(pts() As Point, n%)
  Local tx% = 0, ty% = 0, i%
  For i% = 0 To n% - 1
    tx% = tx% + pts(i%).x : ty% = ty% + pts(i%).y
  Next i%
  Print "Total X:"; tx%; " Total Y:"; ty%
End Sub
Sub Bump(v%)
  v% = v% + 1
End Sub
Dim p As Point = (3, 4)
Print Dist(p)
DoublePoint p
Print p.x; p.y
p = MakePoint(100, 200)
Print p.x; p.y
Dim arr(5) As Point
For i = 0 To 5 : arr(i) = MakePoint(i, 10 * i) : Next
SumAll arr(), 6
DoublePoint arr(5)
Print arr(5).x; arr(5).y
Bump arr(2).x
Bump p.y
Print arr(2).x; p.y
s.boundary.topLeft = p
Print s.boundary.topLeft.y
Sub Counter
  Static c As Point
  Local tmp As Point = (1, 10)
  c.x = c.x + tmp.x
  c.y = c.y + tmp.y
  Print "Call count:"; c.x; " Total:"; c.y
End Sub
Counter
Counter
Counter
