' LINPUT(a%(), #f, n): bytes of a file into a long string (the firmware's
' fun_linputstr: nbr 0..capacity under OPTION BASE 0, then the file number)
OPEN "t.txt" FOR OUTPUT AS #1
PRINT #1, "Hello, world!";
CLOSE #1
DIM s%(3), f!(3)
OPEN "t.txt" FOR INPUT AS #2
PRINT LINPUT(s%(), #2, 5); " "; LLEN(s%()); " "; LGETSTR$(s%(), 1, LLEN(s%()))
PRINT LINPUT(s%(), 2, 20); " "; LGETSTR$(s%(), 1, LLEN(s%()))
PRINT LINPUT(s%(), #2, 4); LLEN(s%())
ON ERROR SKIP : n = LINPUT(s%(), #2, 25) : PRINT MM.ERRMSG$
ON ERROR SKIP : n = LINPUT(s%(), #0, 2) : PRINT MM.ERRMSG$
ON ERROR SKIP : n = LINPUT(s%(), #11, 2) : PRINT MM.ERRMSG$
ON ERROR SKIP : n = LINPUT(s%(), #3, 2) : PRINT MM.ERRMSG$
ON ERROR SKIP : n = LINPUT(f!(), #2, 2) : PRINT MM.ERRMSG$
ON ERROR SKIP : n = LINPUT(s%(), #2) : PRINT MM.ERRMSG$
CLOSE #2
