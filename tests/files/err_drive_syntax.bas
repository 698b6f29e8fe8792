' DRIVE knows A: and B: only
DRIVE "C:"
