' FILES: the folder, directories first then files by name without case,
' "HH:MM DD-MM-YYYY" then the size in 10 columns; the summary line; a
' pattern, a folder pattern and the SIZE, TIME and TYPE orders
FILES
FILES "*.txt"
FILES "sprites/*"
FILES "*", SIZE
FILES "*.*", TIME
FILES , TYPE
CHDIR "sprites"
FILES
FILES "../*.dat"
