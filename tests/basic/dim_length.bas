DIM m$(2) LENGTH 4
m$(0) = "abcd"
PRINT m$(0)
m$(1) = "abcde"
