PRINT UCASE$(LEFT$("hello world", 5)) + "!" + STR$(LEN(MID$("abcdef", 2)))
