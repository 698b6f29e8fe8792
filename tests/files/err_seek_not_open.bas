' SEEK on a file number that is not open (the firmware: File number)
SEEK #4, 1
