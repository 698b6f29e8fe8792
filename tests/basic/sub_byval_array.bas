SUB s(BYVAL a())
END SUB
DIM b(2)
s b()
