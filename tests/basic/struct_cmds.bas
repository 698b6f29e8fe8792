' STRUCT SORT / FIND / COPY / CLEAR / SWAP / EXTRACT / INSERT / PRINT
Type Person
  age As INTEGER
  name As STRING LENGTH 10
  height As FLOAT
End Type
Dim people(3) As Person
people(0).age = 35 : people(0).name = "Charlie" : people(0).height = 1.8
people(1).age = 25 : people(1).name = "alice" : people(1).height = 1.6
people(2).age = 45 : people(2).name = "David" : people(2).height = 1.75
people(3).age = 30 : people(3).name = "Bob" : people(3).height = 1.7
Sub Show
  Local i
  For i = 0 To 3 : Print people(i).name; people(i).age; " "; : Next
  Print
End Sub
Struct Sort people().age
Show
Struct Sort people().name
Show
Struct Sort people().name, 2
Show
Struct Sort people().age, 1
Show
Struct Sort people().height
Show
Print Struct(FIND people().age, 30); Struct(FIND people().name, "David"); Struct(FIND people().age, 99)
Print Struct(FIND people().height, 1.75); Struct(FIND people().age, 25, 1); Struct(FIND people().age, 25.4)
Dim ml%
Print Struct(FIND people().name, "^[A-C]", , ml%); ml%
Print Struct(FIND people().name, "li.e$", , ml%); ml%
Print Struct(FIND people().name, "z+", , ml%); ml%
Dim backup(3) As Person, one As Person, small(1) As Person
Struct Copy people() To backup()
people(0).age = 99
Print backup(0).age; people(0).age
Struct Copy people(2) To one
Print one.name
Struct Clear one
Print one.age; Len(one.name); one.height
Struct Swap people(0), people(3)
Print people(0).name; people(0).age; " "; people(3).name; people(3).age
Dim ages%(3)
Struct Extract people().age, ages%()
Print ages%(0); ages%(1); ages%(2); ages%(3)
Dim FLOAT hs(3) = (1, 2, 3, 4.5)
Struct Insert hs(), people().height
Print people(0).height; people(3).height; people(3).name
Struct Clear people()
Print people(2).age; Len(people(2).name)
people(0).name = "alice" : people(1).name = "" : people(2).name = "David" : people(3).name = "Charlie"
Struct Sort people().name, 4
For i = 0 To 3 : Print "["; people(i).name; "]"; : Next : Print
On Error Skip : Struct Copy people() To one : Print MM.ErrMsg$
On Error Skip : Struct Copy people() To small() : Print MM.ErrMsg$
On Error Skip : Struct Copy people(1).age To one : Print MM.ErrMsg$
On Error Skip : Struct Extract people().name, ages%() : Print MM.ErrMsg$
Dim n5$(3) LENGTH 5
On Error Skip : Struct Extract people().name, n5$() : Print MM.ErrMsg$
On Error Skip : Struct Sort one.age : Print MM.ErrMsg$
On Error Skip : Struct Sort people() : Print MM.ErrMsg$
On Error Skip : Struct Swap people(), one : Print MM.ErrMsg$
On Error Skip : Struct Frob one : Print MM.ErrMsg$
On Error Skip : Print Struct(SIZEOF "nothing") : Print MM.ErrMsg$
On Error Skip : Print Struct(OFFSET "Person", "weight") : Print MM.ErrMsg$
On Error Skip : Print Struct(FIND people().age, "x") : Print MM.ErrMsg$
On Error Skip : Print Struct(FIND people().age, "x", , ml%) : Print MM.ErrMsg$
Type Pt
  x As INTEGER
  y As FLOAT
  s As STRING LENGTH 4
  v(2) As INTEGER
End Type
Dim pt As Pt = (1, 2.5, "ab", 7, 8, -9)
Struct Print pt
Dim pa(1) As Pt
pa(1).s = "z"
Struct Print pa()
Struct Print pa(1)
