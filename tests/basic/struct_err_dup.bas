Print "never"
Type A
  x As INTEGER
End Type
Type a
  y As FLOAT
End Type
