SUB s(a())
END SUB
x = 1
s x
