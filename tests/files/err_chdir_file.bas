' CHDIR into a file
CHDIR "err_chdir_file.bas"
