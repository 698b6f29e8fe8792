PRINT @(10, 20) "hi"
PRINT @(0, 0); "there"
