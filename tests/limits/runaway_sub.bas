' A SUB that calls itself without end stops at the firmware's limit of 50
' nested calls, reported at the call that is one too many.
SUB Deeper(n)
  PRINT n;
  Deeper n + 1
END SUB
Deeper 1
