' The flash slots are memory a program can read, as on the device: PEEK
' and BLIT MEMORY at MM.INFO(FLASH ADDRESS n) + offset read what FLASH DISK
' LOAD put there (0xFF where the slot is erased); POKE there is refused.
FLASH DISK LOAD 2, "img.bin"
a% = MM.INFO(FLASH ADDRESS 2)
PRINT HEX$(a%)
PRINT PEEK(BYTE a%); PEEK(BYTE a% + 4); PEEK(BYTE a% + 8); PEEK(BYTE a% + 257); PEEK(BYTE a% + 258)
PRINT HEX$(PEEK(WORD a% + 4)); " "; HEX$(PEEK(SHORT a%))
' the same image from a variable and from flash lights the same pixels
DIM img%(1) : img%(0) = &H8765432100020004
CLS : BLIT MEMORY PEEK(VARADDR img%()), 0, 0
FOR i = 0 TO 7 : r$ = r$ + HEX$(PIXEL(i MOD 4, i \ 4)) + " " : NEXT
CLS : BLIT MEMORY a%, 0, 0
FOR i = 0 TO 7 : f$ = f$ + HEX$(PIXEL(i MOD 4, i \ 4)) + " " : NEXT
PRINT r$ = f$; r$ <> "0 0 0 0 0 0 0 0 "
ON ERROR SKIP : POKE BYTE a%, 1
PRINT MM.ERRMSG$
ON ERROR SKIP : PRINT PEEK(BYTE MM.INFO(FLASH ADDRESS 3) + 172032)
PRINT MM.ERRMSG$
