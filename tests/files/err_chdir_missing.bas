' CHDIR into a folder that is not there
CHDIR "nowhere"
