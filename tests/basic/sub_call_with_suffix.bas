SUB foo
END SUB
foo%
