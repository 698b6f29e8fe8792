' DRIVE "A:/FORMAT" empties the A: folder (links removed, not followed)
' and makes A: current at its root; B: is not touched
DRIVE "A:"
CHDIR "d"
PRINT CWD$
DRIVE "B:"
DRIVE "a:/format"
PRINT CWD$
PRINT "["; DIR$("*", ALL); "]"
DRIVE "B:"
PRINT DIR$("*", ALL)
