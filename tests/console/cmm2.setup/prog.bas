' main program
#INCLUDE "lib.inc"
Print "main"; MM.CMDLINE$   ' a comment
Hello
