' edge cases of the library (tiny arrays, huge values, impossible
' lengths): each a firmware-style error or result, never a crash (ASan/UBSan)
DIM m(1,1), mi(1,1), one(1), fo(1,1), w%(1)
one(0) = 5
ON ERROR SKIP : MATH M_INVERSE m(), mi() : PRINT MM.ERRMSG$
m(0,0) = 4 : m(1,1) = 1e-300 : MATH M_INVERSE m(), mi() : PRINT mi(0,0)
PRINT MATH(MEDIAN one()), MATH(SD one()), MATH(M_DETERMINANT m())
MATH FFT one(), fo() : PRINT fo(0,0)
SORT one(), , , 1, 1
DIM INTEGER l(1)
ON ERROR SKIP : LONGSTRING APPEND l(), STRING$(9, "x") : PRINT MM.ERRMSG$
PRINT LLEN(l())
ON ERROR SKIP : PRINT LGETBYTE(l(), 8) : PRINT MM.ERRMSG$
SETPIN GP29, DOUT : PORT(GP29, 1) = 1 : PRINT PORT(GP29, 1)
ON ERROR SKIP : PRINT PORT(GP29, 2) : PRINT MM.ERRMSG$
PRINT DATETIME$(-1), LEN(BIN2STR$(SINGLE, 1e300)), STR2BIN(SINGLE, BIN2STR$(SINGLE, 1e300))
c% = MATH(C_CPLX 1e300, -1e300) : PRINT MATH(C_REAL c%)
w%(0) = -5 : PRINT MATH(CRC8 w%())
ON ERROR SKIP : PRINT MATH(CRC8 w%(), 5) : PRINT MM.ERRMSG$
DIM big!(3) = (1e300, -1e300, 5, 6), bi%(3)
ON ERROR SKIP : MATH SCALE big!(), 1e300, bi%() : PRINT MM.ERRMSG$
ON ERROR SKIP : MATH SCALE bi%(), 1e300, bi%() : PRINT MM.ERRMSG$
DIM lo%, hi%
ON ERROR SKIP : MATH WINDOW big!(), 0, 1, big!(), lo%, hi% : PRINT MM.ERRMSG$
PRINT FIELD$("", 3, ""), TRIM$("", "", B), BASE$(2, 0, 255) = STRING$(255, "0")
ON ERROR SKIP : PRINT BASE$(2, -1, 255) : PRINT MM.ERRMSG$
DIM s$(3) = ("b", "", "a", "")
SORT s$(), , 7 : PRINT s$(0); s$(1); s$(2); s$(3)
ON ERROR SKIP : SORT s$(), , , 3, 5 : PRINT MM.ERRMSG$
l(0) = 8
ON ERROR SKIP : LMID(l(), 8) = "yyyyy" : PRINT MM.ERRMSG$
