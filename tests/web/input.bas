' tests/web/input.bas - INPUT reads the keys typed on the page
INPUT "name"; n$
PRINT "hello "; n$; "!"
