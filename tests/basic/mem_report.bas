' MEMORY: the report in the firmware's layout, for the RP2350 VGA build
DIM a%(99)
b$ = "x"
c = 1
MEMORY
DIM big(9999)
MEMORY
