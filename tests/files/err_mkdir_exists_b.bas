' MKDIR of an existing folder on B: (FatFS FR_EXIST)
MKDIR "d"
MKDIR "D"
