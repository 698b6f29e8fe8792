' a C: prefix in a name (no USB drive on this build)
KILL "C:/x"
