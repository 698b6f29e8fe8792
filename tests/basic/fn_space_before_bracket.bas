PRINT SIN (0); LEN ("abc")
