' FIELD$: the manual's two examples, field numbers past the end, several
' delimiters, spaces trimmed around a field
s$ = "foo, boo, zoo, doo"
PRINT "[" + FIELD$(s$, 2, ",") + "]"
PRINT "[" + FIELD$("foo, 'boo, zoo', doo", 2, ",", "'") + "]"
PRINT "[" + FIELD$(s$, 1, ",") + "][" + FIELD$(s$, 4, ",") + "][" + FIELD$(s$, 5, ",") + "]"
PRINT "[" + FIELD$("a;b:c", 3, ";:") + "]"
PRINT "[" + FIELD$("a,,c", 2, ",") + "]"
PRINT "[" + FIELD$("x=1|y=2", 2, "|") + "]"
ON ERROR SKIP
PRINT FIELD$(s$, 0, ",")
PRINT MM.ERRMSG$
