' MKDIR of an existing folder on A: (littlefs LFS_ERR_EXIST)
DRIVE "A:"
MKDIR "d"
MKDIR "d"
