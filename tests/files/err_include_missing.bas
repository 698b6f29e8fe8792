' an include file that is not there
#INCLUDE "missing.inc"
