' PEEK(VARADDR s) + STRUCT(OFFSET ...) reads and writes members as on the device
Type Person
  age As INTEGER
  height As FLOAT
  name As STRING
End Type
Dim p As Person
p.age = 25 : p.height = 1.75 : p.name = "Alice"
b = Peek(VARADDR p)
Print Peek(INTEGER b + Struct(OFFSET "Person", "age"))
Print Peek(FLOAT b + Struct(OFFSET "Person", "height"))
Print Peek(BYTE b + Struct(OFFSET "Person", "name"))
Poke INTEGER b, 42
Print p.age
Dim ps(3) As Person
ps(2).age = 7
Print Peek(INTEGER Peek(VARADDR ps()) + 2 * Struct(SIZEOF "Person"))
