' RMDIR of a folder with files on B: (FatFS FR_DENIED)
MKDIR "d"
COPY "err_rmdir_not_empty_b.bas" TO "d/"
RMDIR "d"
