' CMM2 LOAD in a program: only with R (it then runs the file, prepared by
' the CMM2 loader, "Importing" each include); the file's folder becomes
' current on its drive
ON ERROR SKIP
CMM2 LOAD "sub/next"
PRINT MM.ERRMSG$
CMM2 LOAD "sub/next", R
PRINT "not here"
