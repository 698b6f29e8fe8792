' The FZ fuzz extension: every bas_arg_* helper from BASIC.
DIM a%(3), f!(2, 2), s$(4) LENGTH 10
FZ INT 1, -2, 3.5
FZ WIDE 9223372036854775807, -5
FZ FLT 1, 2.5, "x" = "x"
FZ STR "abc", "" + "d", STR$(5)
FZ ANY 1, 1.5, "s"
FZ TEXT RED, a%(), #3, , 7
FZ CHECK 1, 2
FZ ARR a%()
FZ ARR f!()
FZ ARR s$()
PRINT s$(0), FZ(1), FZ("a", "b", "c"), FZ.N
ON ERROR SKIP 1
FZ ERR "trapped"
PRINT MM.ERRMSG$
ON ERROR SKIP 1
FZ INT 5000
PRINT MM.ERRNO
FZ
FZ NONSENSE
