x = 1E300
y = x * x
