' MATH(CHI_P a()): the chi-square probability in %, on the table's steps
' (expected values: exact p from the chi-square survival function of
' df 1, 2, 4, put on the table's levels, in python)
SUB chip(d$)
  LOCAL i, c, r, nc, nr
  nc = VAL(FIELD$(d$, 1, ";")) : nr = VAL(FIELD$(d$, 2, ";"))
  DIM t(nc - 1, nr - 1)
  i = 3
  FOR c = 0 TO nc - 1
    FOR r = 0 TO nr - 1
      t(c, r) = VAL(FIELD$(d$, i, ";")) : i = i + 1
    NEXT
  NEXT
  PRINT MATH(CHI_P t())
  ERASE t
END SUB
chip "2;2;10;20;30;40"
chip "2;2;20;30;30;20"
chip "2;2;50;10;10;50"
chip "2;2;25;25;25;26"
chip "3;3;10;12;9;11;10;12;9;11;10"
chip "3;2;12;5;7;9;8;14"
DIM big(10, 10)
MATH SET 1, big()
ON ERROR SKIP : PRINT MATH(CHI_P big()) : PRINT MM.ERRMSG$
ON ERROR SKIP : PRINT MATH(CHI_P big(), 2) : PRINT MM.ERRMSG$
