print 22
