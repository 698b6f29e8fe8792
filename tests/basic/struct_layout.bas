' member offsets, sizes and type codes as the manual's layout section gives them
Type Example1
  name As STRING LENGTH 10
  value As INTEGER
End Type
Type Example2
  name As STRING LENGTH 15
  value As INTEGER
End Type
Type Example3
  a As INTEGER
  name As STRING LENGTH 5
  b As INTEGER
End Type
Type Inefficient
  flag As INTEGER
  name As STRING LENGTH 10
  count As INTEGER
End Type
Type Efficient
  flag As INTEGER
  count As INTEGER
  name As STRING LENGTH 10
End Type
Type Person
  age As INTEGER
  height As FLOAT
  name As STRING
End Type
Type Point
  x As INTEGER
  y As INTEGER
End Type
Type Line
  start As Point
  finish As Point
  color As INTEGER
End Type
Type room
  temp As FLOAT
  name As STRING LENGTH 20
End Type
Type Data
  header As INTEGER
  values(9) As FLOAT
End Type
Print Struct(SIZEOF "Example1"); Struct(OFFSET "Example1", "value")
Print Struct(SIZEOF "Example2"); Struct(OFFSET "Example2", "value")
Print Struct(SIZEOF "Example3"); Struct(OFFSET "Example3", "name"); Struct(OFFSET "Example3", "b")
Print Struct(SIZEOF "Inefficient"); Struct(OFFSET "Inefficient", "count")
Print Struct(SIZEOF "Efficient"); Struct(OFFSET "Efficient", "name")
Print Struct(SIZEOF "Person"); Struct(OFFSET "person", "NAME")
Print Struct(SIZEOF "PoInT"); Struct(OFFSET "Point", "y")
Print Struct(SIZEOF "Line"); Struct(OFFSET "Line", "finish"); Struct(OFFSET "Line", "color")
Print Struct(SIZEOF "room")
Print Struct(SIZEOF "Data"); Struct(OFFSET "Data", "values")
Print Struct(TYPE "Person", "age"); Struct(TYPE "Person", "height"); Struct(TYPE "Person", "name")
t$ = "Point"
Print Struct(SIZEOF t$) * 100
