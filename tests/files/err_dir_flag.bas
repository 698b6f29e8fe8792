' DIR$'s type is FILE, DIR or ALL
PRINT DIR$("*", FILES)
