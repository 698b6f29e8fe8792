PRINT CHR$(200) > CHR$(100); "" < "a"; "a" = "a "
