' RMDIR of a folder with files on A:
DRIVE "A:"
MKDIR "d"
COPY "B:/err_rmdir_not_empty_a.bas" TO "d/x"
RMDIR "d"
