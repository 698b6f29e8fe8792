' CMM2 RUN f$, cmdline$ in a program: the file prepared by the CMM2 loader
' runs fresh with MM.CMDLINE$, no "Importing" lines
x = 5
CMM2 RUN "sub/next", "a b"
