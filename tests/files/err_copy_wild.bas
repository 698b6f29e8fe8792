' the bulk copy: not in a program
COPY "*.bas" TO "A:/"
