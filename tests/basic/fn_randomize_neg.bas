' RANDOMIZE -1: no error on the RP2350 (its RANDOMIZE does nothing), seeds here
RANDOMIZE -1
a = RND
RANDOMIZE -1
PRINT a = RND
