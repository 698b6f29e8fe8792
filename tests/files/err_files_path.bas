' FILES in a folder that is not there
FILES "nodir/*"
