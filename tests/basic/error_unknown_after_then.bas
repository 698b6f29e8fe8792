x = 1
IF x THEN FOO
