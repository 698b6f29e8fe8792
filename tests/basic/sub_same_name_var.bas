SUB foo
END SUB
DIM foo
