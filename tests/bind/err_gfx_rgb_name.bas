' an unknown colour word
PRINT RGB(PURPLE)
