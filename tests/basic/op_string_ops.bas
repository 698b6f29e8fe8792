PRINT "ab" + "cd"; "A" < "a"; "abc" < "abd"; "ab" < "abc"; "b" > "abc"; "x" = "x"; "x" <> "y"
