' STRUCT SAVE / LOAD: a structure's bytes as they are in memory (16 a Point)
Type Point
  x As INTEGER
  y As INTEGER
End Type
Dim p As Point = (100, 200)
Dim ps(2) As Point = (1, 2, 3, 4, 5, 6)
Open "point.dat" For Output As #1
Struct Save #1, p
Struct Save #1, ps()
Struct Save #1, ps(1)
Close #1
Dim q As Point, qs(2) As Point, r As Point
Open "point.dat" For Input As #1
Struct Load #1, q
Struct Load #1, qs()
Struct Load #1, r
Close #1
Print q.x; q.y; qs(0).x; qs(2).y; r.x; r.y
On Error Skip
Struct Save #1, ps
Print MM.ErrMsg$
On Error Skip
Struct Save 1, p
Print MM.ErrMsg$
On Error Skip
Struct Save #1, p.x
Print MM.ErrMsg$
