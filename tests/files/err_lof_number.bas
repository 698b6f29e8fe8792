' LOF's file number out of range
PRINT LOF(#12)
