' OPEN FOR OUTPUT / INPUT / APPEND, PRINT #, LINE INPUT #, INPUT #,
' INPUT$, EOF, LOC (1 = the first byte), LOF; PRINT # ends lines in CR LF
OPEN "data.txt" FOR OUTPUT AS #1
PRINT #1, "hello"; 42
PRINT #1, "a,b"
CLOSE #1
OPEN "data.txt" FOR INPUT AS #2
PRINT LOF(#2); LOC(#2); EOF(#2)
LINE INPUT #2, a$
PRINT "["; a$; "]"; LOC(#2)
INPUT #2, b$, c$
PRINT "["; b$; "][" c$; "]"; EOF(#2); LOC(#2)
CLOSE #2
OPEN "DATA.TXT" FOR APPEND AS 3
PRINT LOC(#3); LOF(#3)
PRINT #3, "end"
CLOSE 3
OPEN "data.txt" FOR INPUT AS #1
PRINT "["; INPUT$(5, #1); "]"
PRINT "["; INPUT$(4, 1); "]"
DO WHILE NOT EOF(1)
  LINE INPUT #1, l$
  PRINT "<"; l$; ">"
LOOP
PRINT "["; INPUT$(3, #1); "]"
LINE INPUT #1, l$
PRINT "["; l$; "]"
CLOSE #1
