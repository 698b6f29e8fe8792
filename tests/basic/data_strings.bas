READ a$, b$, c$
PRINT "["; a$; "]["; b$; "]["; c$; "]"
DATA 00110,  hello world  , "quoted, comma"
