SUB hello
  PRINT "hello"
END SUB
hello: hello
