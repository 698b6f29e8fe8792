print "hello "; mm.cmdline$
