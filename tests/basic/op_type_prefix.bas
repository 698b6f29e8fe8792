x = &Z1
