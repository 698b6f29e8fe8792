' a name with a character the firmware refuses
KILL "a<b"
