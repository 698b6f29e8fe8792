PRINT CHR$(65); ASC("A"); ASC(""); CHR$(97); ASC("abc")
