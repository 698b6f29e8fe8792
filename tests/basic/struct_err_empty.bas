Type A
End Type
