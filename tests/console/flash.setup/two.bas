' second prog
print "two"
