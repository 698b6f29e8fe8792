' CHDIR, MKDIR, RMDIR, RENAME work on the current drive only
CHDIR "A:/"
