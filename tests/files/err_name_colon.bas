' a colon after the drive prefix (a TIME$ in a name)
COPY "err_name_colon.bas" TO "log 12:30.txt"
