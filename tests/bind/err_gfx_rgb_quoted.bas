' a quoted colour name is not a colour word
PRINT RGB("RED")
