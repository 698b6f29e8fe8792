' OPEN a folder as a file on A:
DRIVE "A:"
MKDIR "d"
OPEN "d" FOR INPUT AS #1
