x = 7
PRINT x / 2; x \ 2
