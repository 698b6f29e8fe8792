' COPY onto itself
COPY "err_copy_same.bas" TO "ERR_COPY_SAME.BAS"
