' KEYDOWN takes 0..8, not a key code
PRINT KEYDOWN(128)
