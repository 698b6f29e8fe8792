' writing to a file opened for INPUT on B: (FatFS FR_DENIED)
OPEN "err_write_input_b.bas" FOR INPUT AS #1
PRINT #1, "x"
