Print "a"
End Type
