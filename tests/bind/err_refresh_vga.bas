' REFRESH is not a command of the VGA (and HDMI) build
REFRESH
