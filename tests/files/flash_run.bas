' FLASH CHAIN n keeps the variables (and open files), FLASH RUN n starts
' afresh; a slot that holds no program is "Flash slot empty"; the commands
' that change slots are for the prompt only
ON ERROR IGNORE
FLASH SAVE 1
PRINT "save: "; MM.ERRMSG$
FLASH OVERWRITE 1
PRINT "overwrite: "; MM.ERRMSG$
FLASH ERASE 1
PRINT "erase: "; MM.ERRMSG$
FLASH ERASE ALL
PRINT "erase all: "; MM.ERRMSG$
FLASH LOAD 1
PRINT "load: "; MM.ERRMSG$
FLASH CHAIN 3
PRINT "chain 3: "; MM.ERRMSG$
FLASH RUN 4
PRINT "run 4: "; MM.ERRMSG$
FLASH DISK LOAD 3, "flash_run.bas"
PRINT "disk load: "; MM.ERRMSG$
FLASH LIST
ON ERROR ABORT
a = 42 : b$ = "kept"
OPEN "keep.txt" FOR OUTPUT AS #1
FLASH CHAIN 1
