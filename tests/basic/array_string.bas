DIM s$(2)
s$(1) = "mid"
PRINT "["; s$(0); "]"; s$(1)
