' symbolic links that lead outside the drive are refused for every use
' (read, write, create through, delete, enter, list); links inside work
ON ERROR SKIP
COPY "canary.txt" TO "got"
PRINT MM.ERRMSG$
ON ERROR SKIP
COPY "out/canary" TO "got"
PRINT MM.ERRMSG$
ON ERROR SKIP
COPY "escape_symlink.bas" TO "out/new.txt"
PRINT MM.ERRMSG$
ON ERROR SKIP
COPY "escape_symlink.bas" TO "dangling"
PRINT MM.ERRMSG$
ON ERROR SKIP
COPY "escape_symlink.bas" TO "canary.txt"
PRINT MM.ERRMSG$
ON ERROR SKIP
KILL "out/canary"
PRINT MM.ERRMSG$
ON ERROR SKIP
KILL "canary.txt"
PRINT MM.ERRMSG$
ON ERROR SKIP
MKDIR "out/d"
PRINT MM.ERRMSG$
ON ERROR SKIP
CHDIR "out"
PRINT MM.ERRMSG$
ON ERROR SKIP
RENAME "escape_symlink.bas" AS "out/moved"
PRINT MM.ERRMSG$
ON ERROR SKIP
COPY "zero" TO "got"
PRINT MM.ERRMSG$
DRIVE "A:"
ON ERROR SKIP
COPY "out/canary" TO "got"
PRINT MM.ERRMSG$
DRIVE "B:"
f$ = DIR$("*", ALL)
DO WHILE f$ <> ""
  PRINT f$; " ";
  f$ = DIR$()
LOOP
PRINT
COPY "escape_symlink.bas" TO "alias/"
PRINT DIR$("alias/*")
