' OPEN FOR INPUT of a file that is not there
OPEN "none.txt" FOR INPUT AS #1
