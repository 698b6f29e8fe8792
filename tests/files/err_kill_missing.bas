' KILL of a file that is not there
KILL "nothing.txt"
