' INPUT waits (on the virtual clock) for keys the script types later
INPUT "n"; n
PRINT n, TIMER >= 2000
