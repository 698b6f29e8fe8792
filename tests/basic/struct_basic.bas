' TYPE / DIM / member access (docs/MMBasic_Structures_Manual.md)
Type Point
  x As INTEGER
  y As INTEGER
End Type
Type Person
  age As INTEGER
  height As FLOAT
  name As STRING LENGTH 20
End Type
Dim p As Point = (100, 200)
Print p.x; p.y
p.x = p.x + 5 : p.y = p.x * 2
Print p.x; p.y
Dim q As Point
Print q.x; q.y
q = p
p.x = 1
Print q.x; q.y; p.x
Dim ps(4) As Point
For i = 0 To 4 : ps(i).x = i * 10 : ps(i).y = i * 20 : Next
Print ps(3).x; ps(4).y
ps(1) = ps(4)
Print ps(1).x; ps(1).y
Print Bound(ps())
Dim who As Person = (25, 1.75, "Alice")
Print who.name; who.age; who.height
who.name = who.name + " B"
Print who.name; Len(who.name)
Dim grid(2, 3) As Point
grid(2, 3).x = 7 : grid(1, 2).y = 8
Print grid(2, 3).x; grid(1, 2).y; grid(0, 0).x
Dim pts(2) As Point = (10, 20, 30, 40, 50, 60)
Print pts(0).x; pts(1).y; pts(2).x; pts(2).y
Dim p1 As Point, p2 As Point
p1.x = 3 : p2.x = 4
Print Sqr(p1.x * p1.x + p2.x * p2.x)
Dim my.var = 5
Print my.var
