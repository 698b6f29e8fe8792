' KILL, RENAME, COPY on B: and between drives (also with the A2B / B2A
' mode words); B: finds names in any case; COPY to a folder keeps the name
COPY "hello.txt" TO "copy.txt"
COPY "HELLO.TXT" TO "A:/hello.txt"
MKDIR "save"
COPY "copy.txt" TO "save/"
COPY "copy.txt" TO "save\two.txt"
RENAME "copy.txt" AS "save/moved.txt"
RENAME "save/two.txt" AS "save/TWO.TXT"
KILL "SAVE/MOVED.TXT"
COPY B2A "save/TWO.TXT" TO "/b2a.txt"
DRIVE "A:"
COPY A2B "b2a.txt" TO "save/a2b.txt"
COPY "hello.txt" TO "gone.txt"
KILL "gone.txt"
DRIVE "B:"
PRINT DIR$("*", ALL); " "; DIR$(); " "; DIR$(); " "; DIR$()
PRINT DIR$("save/*"); " "; DIR$(); " "; DIR$(); " ["; DIR$(); "]"
PRINT DIR$("A:/*"); " "; DIR$(); " ["; DIR$(); "]"
