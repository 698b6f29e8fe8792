SUB s(a)
END SUB
s 1, 2, 3
