' reading a file opened for APPEND on B: (FatFS FR_DENIED)
OPEN "f" FOR APPEND AS #1
PRINT INPUT$(1, #1)
