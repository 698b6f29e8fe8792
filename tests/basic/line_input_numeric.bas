x = 1
LINE INPUT "no? ", x
