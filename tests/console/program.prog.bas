Print "start "; mm.cmdline$
For i = 1 To 2
  Print "i="; i
Next
End
Print "after end"; i
Sub twice(v)
  Print v * 2
End Sub
