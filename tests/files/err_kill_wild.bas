' the bulk erase asks for confirmation: not in a program
KILL "*.bas", ALL
