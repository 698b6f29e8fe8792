' LOAD BMP of a file that is not there (".bmp" added to the name)
LOAD BMP "nothere"
