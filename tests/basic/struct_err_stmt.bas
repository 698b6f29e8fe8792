Type Point
  x As INTEGER
Print 1
