' FLASH DISK LOAD n, f$ [, O]: the file's bytes into slot n, at most the
' slot's 172032 bytes (MAX_PROG_SIZE of the RP2350 VGA build); no
' extension is added; a slot in use needs O
ON ERROR IGNORE
FLASH DISK LOAD 1, "ok.bin"
FLASH DISK LOAD 1, "ok.bin"
PRINT "again: "; MM.ERRMSG$
FLASH DISK LOAD 2, "big.bin"
PRINT "big: "; MM.ERRMSG$
FLASH DISK LOAD 2, "ok"
PRINT "no extension: "; MM.ERRMSG$
FLASH DISK LOAD 2, "/etc/passwd"
PRINT "absolute: "; MM.ERRMSG$
FLASH DISK LOAD 0, "ok.bin"
PRINT "slot 0: "; MM.ERRMSG$
FLASH DISK LOAD 1, "ok.bin", Y
PRINT "flag: "; MM.ERRMSG$
FLASH DISK LOAD 1, "flash_disk.bas", O
FLASH DISK LOAD 2, "ok.bin", OVERWRITE
FLASH LIST
