' A: full: a write that needs littlefs blocks A: does not have fails
' with the firmware's error before it changes anything (fill and
' keep.dat leave one block of 4096 bytes free, a_full.setup)
DRIVE "A:"
PRINT MM.INFO(FREE SPACE)
OPEN "log.txt" FOR OUTPUT AS #1
FOR i = 1 TO 16
  PRINT #1, STRING$(254, "a")
NEXT
PRINT MM.INFO(FREE SPACE)
ON ERROR SKIP
PRINT #1, "b"
PRINT MM.ERRMSG$
ON ERROR SKIP
PRINT #1, "c"
PRINT MM.ERRMSG$
PRINT MM.INFO(FILESIZE "log.txt")
OPEN "log.txt" FOR INPUT AS #2
LINE INPUT #2, l$
PRINT LEN(l$); LEFT$(l$, 3)
CLOSE #2
DIM a%(700)
ON ERROR SKIP
SAVE DATA "keep.dat", PEEK(VARADDR a%()), 5000
PRINT MM.ERRMSG$
PRINT MM.INFO(FILESIZE "keep.dat")
SAVE DATA "keep.dat", PEEK(VARADDR a%()), 4000
PRINT MM.INFO(FILESIZE "keep.dat")
ON ERROR SKIP
COPY "keep.dat" TO "copy.dat"
PRINT MM.ERRMSG$
PRINT MM.INFO(EXISTS FILE "copy.dat")
ON ERROR SKIP
MKDIR "d"
PRINT MM.ERRMSG$
ON ERROR SKIP
SAVE IMAGE "shot"
PRINT MM.ERRMSG$
PRINT MM.INFO(EXISTS FILE "shot.bmp")
KILL "log.txt"
COPY "keep.dat" TO "copy.dat"
PRINT MM.INFO(FILESIZE "copy.dat"); MM.INFO(FREE SPACE)
