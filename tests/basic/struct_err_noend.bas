Type Point
  x As INTEGER
