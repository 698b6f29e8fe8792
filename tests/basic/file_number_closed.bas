' without a file layer no channel 1..10 is open
PRINT #1, "x"
