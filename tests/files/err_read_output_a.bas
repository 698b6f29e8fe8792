' reading a file opened for OUTPUT on A: (LFS_ERR_BADF)
OPEN "A:/f" FOR OUTPUT AS #1
LINE INPUT #1, a$
