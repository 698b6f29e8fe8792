FOR i = 1 3
