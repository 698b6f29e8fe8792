Sub Hello
  Print "hello from lib"
End Sub
