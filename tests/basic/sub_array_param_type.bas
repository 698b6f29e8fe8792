SUB s(a%())
END SUB
DIM b!(2)
s b!()
