' COPY into a folder that is not there
COPY "err_copy_not_dir.bas" TO "nodir/"
