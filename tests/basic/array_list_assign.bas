DIM INTEGER map%(15)
map%() = 1,1,1,1, 1,0,0,1, 1,0,0,1, 1,1,1,1
PRINT map%(0); map%(5); map%(15)
DIM s$(2)
s$() = "a", "b"
PRINT s$(0); s$(1); "|"; s$(2); "|"
