' NAME().member where a command takes an array: MATH, ARRAY, SORT, RAY MAP
Type Pt
  x As FLOAT
  y As FLOAT
  n As INTEGER
  s As STRING LENGTH 8
End Type
Dim a(3) As Pt
For i = 0 To 3 : a(i).x = i : a(i).y = 10 * i : a(i).n = 5 - i : a(i).s = Chr$(68 - i) : Next
Math Scale a().x, 2, a().x
Math C_ADD a().x, a().y, a().y
Print a(3).x; a(3).y; Math(SUM a().y); Math(MAX a().n)
Array Set 7, a().n
Print a(0).n; a(3).n; a(2).x; a(1).s
Dim idx%
Print Math(MIN a().y, idx%); idx%; Math(MEAN a().x)
Dim FLOAT plain(3)
Math Add a().y, 1, plain()
Print plain(0); plain(3)
Sort a().x
Print a(0).x; a(3).x
On Error Skip : Sort a().s : Print MM.ErrMsg$
Type Cell
  c As INTEGER
  f As FLOAT
End Type
Dim m(8) As Cell
For i = 0 To 8 : m(i).c = 1 : Next
m(4).c = 0
Ray Map 3, 3, m().c
Print Ray(CELL 1, 1); Ray(CELL 0, 0)
