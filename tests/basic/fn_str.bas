PRINT STR$(5); "|"; STR$(-5); "|"; STR$(2.5); "|"; STR$(1/3); "|"; STR$(1E7)
