' RUN of a program in another folder: its #INCLUDEs are found beside it
' (the loader works from the program's folder), while the current folder
' stays where it was
RUN "src/prog.bas"
