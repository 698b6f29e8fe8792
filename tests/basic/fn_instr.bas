PRINT INSTR("hello", "l"); INSTR(4, "hello", "l"); INSTR("hello", "z"); INSTR("abc", ""); INSTR(2, "abcabc", "abc")
