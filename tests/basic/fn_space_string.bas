PRINT "["; SPACE$(3); "]"; STRING$(3, "xy"); STRING$(2, 65); "["; SPACE$(0); "]"
