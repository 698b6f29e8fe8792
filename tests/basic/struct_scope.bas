' STATIC and LOCAL structures, a FUNCTION returning a STATIC one, REDIM and ERASE
Type Statistics
  count As INTEGER
  sum As FLOAT
  min As FLOAT
  max As FLOAT
End Type
Function UpdateStats(value!) As Statistics
  Static stats As Statistics
  stats.count = stats.count + 1
  stats.sum = stats.sum + value!
  If stats.count = 1 Then
    stats.min = value! : stats.max = value!
  Else
    If value! < stats.min Then stats.min = value!
    If value! > stats.max Then stats.max = value!
  End If
  UpdateStats = stats
End Function
Dim s As Statistics
s = UpdateStats(10.5)
s = UpdateStats(5.25)
s = UpdateStats(15.75)
Print "Count:"; s.count; " Sum:"; s.sum; " Min:"; s.min; " Max:"; s.max
Type P2
  x As INTEGER
  name As STRING LENGTH 6
End Type
Sub Keep
  Static k(2) As P2 = (1, "a", 2, "b", 3, "c")
  k(0).x = k(0).x + 100
  Print k(0).x; k(2).x; k(1).name
End Sub
Keep
Keep
Sub Loc(n%)
  Local q As P2 = (7, "loc")
  q.x = q.x + n%
  Print q.x; q.name
  If n% < 2 Then Loc n% + 1
  Print q.x
End Sub
Loc 1
Dim r(2) As P2
r(2).x = 42 : r(2).name = "two"
ReDim Preserve r(4)
Print r(2).x; r(2).name; r(4).x; Bound(r())
ReDim r(1)
Print r(1).x; Len(r(1).name); Bound(r())
Erase r
Dim r As P2
r.x = 9
Print r.x
