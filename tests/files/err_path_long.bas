' a path over 127 characters through the current folder
MKDIR STRING$(100, "d")
CHDIR STRING$(100, "d")
KILL STRING$(30, "f")
