PRINT "a\tb"
OPTION ESCAPE
PRINT "a\tb"; "\q"; "\065"; "\&41"; "\\"
