' RENAME onto an existing name on A:
DRIVE "A:"
COPY "B:/err_rename_exists_a.bas" TO "x"
COPY "x" TO "y"
RENAME "x" AS "y"
