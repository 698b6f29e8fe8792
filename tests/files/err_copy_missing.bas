' COPY of a file that is not there
COPY "nothing" TO "x"
