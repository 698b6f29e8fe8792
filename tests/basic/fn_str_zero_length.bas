PRINT STR$(1, 2, 0, "")
