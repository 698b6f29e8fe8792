SUB deep(n)
  deep n + 1
END SUB
deep 1
