' A: is sized as the RP2350 VGA edition's flash file system on a 4 MB
' Pico 2 (4194304 - 1740800 bytes); free space counts littlefs blocks of
' 4096: two for each folder (the root's too), a file's bytes in whole
' blocks (an empty file none)
DRIVE "A:"
PRINT MM.INFO(DISK SIZE); MM.INFO(FREE SPACE)
OPEN "big.dat" FOR OUTPUT AS #1
PRINT #1, STRING$(250, "x");
FOR i = 1 TO 19
  PRINT #1, STRING$(250, "y");
NEXT
CLOSE #1
PRINT MM.INFO(FILESIZE "big.dat"); MM.INFO(FREE SPACE)
OPEN "empty" FOR OUTPUT AS #1
CLOSE #1
MKDIR "d"
PRINT MM.INFO(FREE SPACE)
DRIVE "B:"
PRINT MM.INFO(DRIVE)
