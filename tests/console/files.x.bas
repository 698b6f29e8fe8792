Print "hello "; mm.cmdline$
