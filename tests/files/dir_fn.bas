' DIR$: FILE (the default), DIR and ALL; the manual's wildcards; "*.*"
' misses names without an extension; B: in name order without case,
' A: in byte order (upper case first)
f$ = DIR$("*.*", FILE)
DO WHILE f$ <> ""
  PRINT f$;" ";
  f$ = DIR$()
LOOP
PRINT
f$ = DIR$("*", DIR)
DO WHILE f$ <> ""
  PRINT f$;" ";
  f$ = DIR$()
LOOP
PRINT
f$ = DIR$("*", ALL)
DO WHILE f$ <> ""
  PRINT f$;" ";
  f$ = DIR$()
LOOP
PRINT
PRINT DIR$("X?X.*"); " "; DIR$(); " ["; DIR$(); "]"
PRINT DIR$("*.BAS"); " "; DIR$()
PRINT "["; DIR$("nothing*"); "]"
PRINT DIR$("A:/*.bas"); " "; DIR$(); " "; DIR$(); " ["; DIR$(); "]"
PRINT DIR$("A:*", DIR)
PRINT DIR$("levels/*", ALL); "|"
PRINT DIR$(""); " "; DIR$("dir_fn")
