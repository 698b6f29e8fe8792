' SPRITE(A, n): the address of buffer n's pixels in the memory model, as
' PEEK and POKE reach them. A 5 x 1 sprite of red, blue, white, green,
' black is the RGB121 codes 8, 1, 15, 6, 0 packed two a byte, the even
' pixel low: bytes 8 + 16 * 1 = 24, 15 + 16 * 6 = 111, 0 (hand-computed
' from the manual's packing). POKE changes the image SHOW draws; a copy
' shares its master's pixels, so its address is the master's; an empty
' or closed buffer answers 0 and its old address is not memory any more.
OPTION CONSOLE SERIAL
MODE 2
DIM c%(4) = (&HFF0000, &H0000FF, &HFFFFFF, &H00FF00, 0)
PRINT "empty"; SPRITE(A, 1)
SPRITE LOADARRAY 1, 5, 1, c%()
a% = SPRITE(A, 1)
PRINT "nonzero"; a% <> 0
FOR i = 0 TO 2 : PRINT PEEK(BYTE a% + i); : NEXT : PRINT
' pixel 0 becomes yellow (14), pixel 1 stays blue
POKE BYTE a%, 14 + 16 * 1
SPRITE SHOW 1, 10, 10, 1
PRINT "yellow"; PIXEL(10, 10) = RGB(YELLOW); "blue"; PIXEL(11, 10) = RGB(BLUE)
SPRITE COPY 1, 2, 1
PRINT "copy shares"; SPRITE(A, 2) = a%
' two buffers have addresses of their own
SPRITE LOADARRAY 3, 5, 1, c%()
PRINT "distinct"; SPRITE(A, 3) <> a%; PEEK(BYTE SPRITE(A, 3))
' reading past the image's 3 bytes is not memory
ON ERROR SKIP
x = PEEK(BYTE a% + 3)
PRINT MM.ERRMSG$ = "Address &H" + HEX$(a% + 3, 8) + " is not in a variable"
b% = SPRITE(A, 3)
SPRITE CLOSE 3
PRINT "closed"; SPRITE(A, 3)
ON ERROR SKIP
x = PEEK(BYTE b%)
PRINT MM.ERRMSG$
PRINT "buffer 1 still"; PEEK(BYTE a%)
