' MM.INFO$(CURRENT) / MM.INFO$(PATH): the program's file and its folder
' (B: is the folder of the program started); MM.INFO$(SDCARD): B: usable
PRINT MM.INFO$(CURRENT); " "; MM.INFO$(PATH); " "; MM.INFO$(SDCARD)
CHDIR "sub"
RUN "two"
