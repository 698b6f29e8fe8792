' LOAD BMP names its file on the drives only: a host path is a B: path
LOAD BMP "/etc/passwd"
