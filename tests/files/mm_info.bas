' the MM.INFO file properties: EXISTS FILE (1 file, -1 folder, 0 none),
' EXISTS DIR, FILESIZE (0 for none or a folder), DRIVE; a link out of the
' drive is "not there"
PRINT MM.INFO(EXISTS FILE "five.txt"); MM.INFO(EXISTS FILE "FIVE.TXT"); MM.INFO(EXISTS FILE "dir"); MM.INFO(EXISTS FILE "none")
PRINT MM.INFO(EXISTS DIR "dir"); MM.INFO(EXISTS DIR "five.txt"); MM.INFO(EXISTS DIR "/"); MM.INFO(EXISTS DIR "none")
PRINT MM.INFO(FILESIZE "five.txt"); MM.INFO(FILESIZE "dir"); MM.INFO(FILESIZE "none")
PRINT MM.INFO(EXISTS FILE "out.txt"); MM.INFO(FILESIZE "out.txt"); MM.INFO(EXISTS FILE "../outside/canary")
PRINT MM.INFO$(DRIVE); " "; MM.INFO(DRIVE)
DRIVE "A:"
PRINT MM.INFO$(DRIVE); MM.INFO(EXISTS FILE "five.txt"); MM.INFO(EXISTS FILE "B:/five.txt")
PRINT MM.INFO(FREE SPACE) > 0; MM.INFO(DISK SIZE) >= MM.INFO(FREE SPACE)
