' CALL / CALL() with a name written as a call with empty brackets: "hi()" names
' SUB hi, as the firmware's CALL runs the string as the start of a call
Sub hi
 Print "hi"
End Sub
Function f%(a)
 f% = a * 2
End Function
Call "hi()"
Call "HI ( ) "
Print Call("f%()", 4)
On Error Skip : Call "hi(1)" : Print MM.ErrMsg$
