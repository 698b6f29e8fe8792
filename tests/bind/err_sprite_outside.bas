' sprite files are read on the drives only: a host path is a B: path (no /etc there)
SPRITE LOAD "/etc/passwd"
