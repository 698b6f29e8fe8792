CALL "nosuch"
