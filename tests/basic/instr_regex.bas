' INSTR and LINSTR with a size variable: the search string is a POSIX
' basic regular expression as the manual describes it (expected values
' from python3's re with the same pattern in its own syntax)
t$ = "The IP is 192.168.1.20 today"
p = INSTR(t$, "\<[0-9]\{1,3\}\.[0-9]\{1,3\}\.[0-9]\{1,3\}\.[0-9]\{1,3\}\>", sz)
PRINT p; sz; " "; MID$(t$, p, sz)
PRINT INSTR(1, "aaa bbb", "b\+", n%); n%
PRINT INSTR(6, "ab ab ab", "ab", m); m
PRINT INSTR("hello", "x*", q); q
PRINT INSTR("hello", "z", q); q
PRINT INSTR("Hello World", "[[:upper:]][[:lower:]]*$", q); q
PRINT INSTR("cat dog", "\(dog\|cat\)", q); q
ON ERROR SKIP : PRINT INSTR(3, "abc", "b", 1) : PRINT MM.ERRMSG$
ON ERROR SKIP : PRINT INSTR("abc", "\(", q) : PRINT MM.ERRMSG$
ON ERROR SKIP : PRINT INSTR("abc", "b", w$) : PRINT MM.ERRMSG$
ON ERROR SKIP : PRINT INSTR(1, "abc", "b", q, 5) : PRINT MM.ERRMSG$
DIM L%(10)
LONGSTRING APPEND L%(), "xxabcabc123"
PRINT LINSTR(L%(), "[0-9]\+", 1, ls); ls
PRINT LINSTR(L%(), "abc", 5, ls); ls
