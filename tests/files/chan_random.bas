' RANDOM: read and write the same file; it opens at the end (LOC = size + 1);
' SEEK pos puts the next byte at pos; writing past the old end grows it
OPEN "rec.dat" FOR OUTPUT AS #1
PRINT #1, "AAAABBBBCCCC";
CLOSE #1
OPEN "rec.dat" FOR RANDOM AS #1
PRINT LOC(#1); LOF(#1); EOF(#1)
SEEK #1, 5
PRINT INPUT$(4, #1); LOC(#1)
SEEK #1, 5
PRINT #1, "bbbb";
PRINT LOC(#1)
PRINT INPUT$(2, #1)
SEEK #1, 13
PRINT #1, "DD";
PRINT LOF(#1); EOF(#1)
SEEK #1, 1
PRINT INPUT$(255, #1)
CLOSE #1
OPEN "new.dat" FOR RANDOM AS #2
PRINT LOF(#2); EOF(#2)
PRINT #2, "xyz";
SEEK #2, 2
PRINT INPUT$(9, #2)
CLOSE #2
