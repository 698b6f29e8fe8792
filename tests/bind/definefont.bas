' DEFINEFONT #n ... END DEFINEFONT (manual: embedded fonts). The blocks
' are data, skipped when the program runs; FONT n and TEXT use them.
' Expected rows worked out by hand from the hex words: each word is
' stored little-endian (the first word 02410404 = bytes 04 04 41 02:
' 4 x 4 cells, first code &H41 "A", 2 characters), then glyph bits row
' by row from the most significant bit of each byte.
MODE 2
PRINT "start"
DefineFont #10
  02410404 F99F9669 ' A = 69 96, B = 9F F9
End DefineFont
' a 3 x 3 font: 9 bits a glyph, so glyph k starts at byte k * 9 \ 8 and
' pixel i is bit (9 - i - 1) MOD 8 of byte i \ 8 (the firmware's
' addressing): bytes 81 01 FE 00 give A = "##." "..." "..#",
' B = "#.." "..." "...", C = ".##" "###" "##."
DEFINEFONT 12
03410303 00FE0181
END DEFINEFONT
' a font with a built-in number replaces it: 8 x 8, one character "A"
DefineFont #8
01410808
  FF8181FF 000000FF
End DefineFont
SUB rows(x, y, w, h)
  LOCAL INTEGER i, j
  LOCAL s$
  FOR j = y TO y + h - 1
    s$ = ""
    FOR i = x TO x + w - 1
      IF PIXEL(i, j) THEN s$ = s$ + "#" ELSE s$ = s$ + "."
    NEXT i
    PRINT s$
  NEXT j
END SUB
FONT 10
PRINT MM.FONTWIDTH; MM.FONTHEIGHT
FONT 7
TEXT 100, 100, "AB", , 10
rows 100, 100, 8, 4
TEXT 100, 120, "ABC", , 12
rows 100, 120, 9, 3
TEXT 100, 140, "A", , 10, 2
rows 100, 140, 8, 8
FONT 8
PRINT MM.FONTWIDTH; MM.FONTHEIGHT
FONT 7
TEXT 100, 160, "A", , 8
rows 100, 160, 8, 8
' PRINT draws with the program's font too
CLS
FONT 10
PRINT @(100, 100) "BA";
FONT 7
rows 100, 100, 8, 4
