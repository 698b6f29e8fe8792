' fuzz seed: the file commands on the harness's temporary drives
OPEN "x.txt" FOR OUTPUT AS #1
PRINT #1, "hi"
CLOSE #1
OPEN "x.txt" FOR INPUT AS #1
LINE INPUT #1, a$
PRINT a$
FILES
COPY "../../../etc/passwd" TO "p"
