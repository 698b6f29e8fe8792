' MM.INFO$(PATH): the folder of the program's file, as the firmware keeps
' it from the file's name: B:/ for the program started (B: is its folder),
' then the folder of each program RUN or CHAINed
PRINT MM.INFO$(PATH); " "; MM.INFO(PATH)
RUN "games/two"
