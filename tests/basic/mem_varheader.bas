' PEEK(VARHEADER v): the address of v's entry in the firmware's variable
' table (RP2350: name[32], type @32 (1 float, 2 string, 4 integer, +&H10
' without a suffix), level @33, size @34 (a string's LENGTH), namelen @35,
' dims[5] 32-bit upper bounds @36, the value or data address @56); splib
' reads a string array's LENGTH at +34
Dim s$(4) Length 20
Dim n%(2, 3)
x! = 2.5
h% = Peek(VarHeader s$())
Print Peek(Byte h% + 34); Peek(Byte h% + 32); Peek(Byte h% + 35); Peek(Byte h%); Peek(Byte h% + 1)
Print Peek(Word Peek(VarHeader n%()) + 36); Peek(Word Peek(VarHeader n%()) + 40); Peek(Word Peek(VarHeader n%()) + 44)
Print Peek(Float Peek(VarHeader x!) + 56); Peek(Byte Peek(VarHeader x!) + 32)
Print Peek(Integer Peek(VarHeader s$()) + 56) = Peek(VarAddr s$())
f s$()
Sub f(a$())
  Local t$(3) Length Peek(Byte Peek(VarHeader a$()) + 34)
  On Error Skip : t$(1) = String$(25, "x")
  Print MM.ErrMsg$
End Sub
On Error Skip : Poke Byte Peek(VarHeader x!) + 56, 1
Print MM.ErrMsg$
Dim y
Print Peek(Byte Peek(VarHeader y) + 32); Peek(Byte Peek(VarHeader y) + 35)
