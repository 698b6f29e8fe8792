' the first code of a font must be printable (&H20 or more)
DefineFont #10
  02100404 F99F9669
End DefineFont
