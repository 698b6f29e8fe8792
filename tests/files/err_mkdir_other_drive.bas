' MKDIR on the drive that is not current
MKDIR "A:/x"
