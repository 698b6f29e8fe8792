' ".." cannot climb out of the drive: "../outside/canary" is
' B:/outside/canary, which is not there; CHDIR ".." at the root stays
ON ERROR SKIP
COPY "../outside/canary" TO "got"
PRINT MM.ERRMSG$
ON ERROR SKIP
COPY "../../../../../../../etc/passwd" TO "got"
PRINT MM.ERRMSG$
ON ERROR SKIP
KILL "../outside/canary"
PRINT MM.ERRMSG$
ON ERROR SKIP
RENAME "escape_dotdot.bas" AS "../outside/moved"
PRINT MM.ERRMSG$
COPY "escape_dotdot.bas" TO "../../copy.bas"
CHDIR "../../.."
PRINT CWD$
PRINT DIR$("*", ALL); " "; DIR$(); " ["; DIR$(); "]"
KILL "../copy.bas"
