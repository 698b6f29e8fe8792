print sqr(-4)
