' RAY SPRITE buffer outside 1..64
RAY SPRITE 0, 65, 1, 1
