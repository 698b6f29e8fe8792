SUB acc(v)
  STATIC INTEGER h(2), k
  h(k) = v
  k = k + 1
  IF k = 3 THEN PRINT h(0); h(1); h(2)
END SUB
acc 4: acc 5: acc 6
