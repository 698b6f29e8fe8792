' FLASH LOAD IMAGE n, f$ [, O]: a BMP's pixels as RGB121 pairs into a
' flash slot (".bmp" added), the slot kept outside the drives; the slot's
' bytes are checked against tests/files/oracle/flash_image.py
ON ERROR IGNORE
FLASH LOAD IMAGE 1, "tiles"
FLASH LOAD IMAGE 1, "tiles.bmp"
PRINT "again: "; MM.ERRMSG$
FLASH LOAD IMAGE 1, "tiles", O
FLASH LOAD IMAGE 2, "huge"
FLASH LIST
FLASH LOAD IMAGE 2, "odd", OVERWRITE
FLASH LOAD IMAGE 3, "pal"
FLASH LOAD IMAGE 4, "pal"
PRINT "slot 4: "; MM.ERRMSG$
FLASH LOAD IMAGE 1, "pal", X
PRINT "flag: "; MM.ERRMSG$
FLASH LOAD IMAGE 1
PRINT "count: "; MM.ERRMSG$
FLASH LOAD IMAGE 1, "nothere", O
PRINT "missing: "; MM.ERRMSG$
FLASH LOAD IMAGE 1, "../outside/canary", O
PRINT "outside: "; MM.ERRMSG$
FLASH LOAD IMAGE 1, "flash_image.bas", O
PRINT "not a bmp: "; MM.ERRMSG$
FLASH LIST
