' FLAGS are cleared by CHAIN (and RUN) as the firmware's ClearRuntime does,
' while the variables are kept
FLAGS = 5
k% = 3
PRINT MM.FLAGS
CHAIN "second.bas"
