' Every level of an endless recursion allocates two LOCAL arrays (64 MB and
' 25 MB, touched): "Not enough memory" once the program's variables would
' pass 256 MB, long before the host's memory - not an abort.
SUB Hoard(n)
  LOCAL a(8000000)
  LOCAL b$(100000)
  a(n) = n
  b$(n) = STRING$(200, "x")
  PRINT n;
  Hoard n + 1
END SUB
Hoard 1
