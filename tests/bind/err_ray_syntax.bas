' an unknown RAY sub-command
RAY JUMP 1
