' MM.INFO$(MODIFIED f$): "YYYY-MM-DD HH:MM:SS" of the file's last change
' (the seconds even, as FAT and the firmware's littlefs attribute keep
' them); a folder has one too; no such file or a drive root: ""
PRINT MM.INFO$(MODIFIED "notes.txt")
PRINT MM.INFO(MODIFIED "Saves")
PRINT MM.INFO$(MODIFIED "A:/a.txt")
PRINT "["; MM.INFO$(MODIFIED "nothing.txt"); "]["; MM.INFO$(MODIFIED "B:/"); "]"
