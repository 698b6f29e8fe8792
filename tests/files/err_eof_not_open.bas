' EOF of a file number that is not open
PRINT EOF(#1)
