' console editing as the firmware's: a tab becomes spaces to the next
' multiple of 4, backspace removes a character (echo "\b \b"), key codes
' such as the arrows are ignored
LINE INPUT s$
PRINT "[" + s$ + "]"; LEN(s$)
