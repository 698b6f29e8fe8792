READ n
DATA "x"
