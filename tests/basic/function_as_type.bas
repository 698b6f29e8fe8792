FUNCTION half(x AS INTEGER) AS FLOAT
  half = x / 2
END FUNCTION
PRINT half(5); half(4.6)
