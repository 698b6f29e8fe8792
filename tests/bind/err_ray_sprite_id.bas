' RAY SPRITE id outside 0..31
RAY SPRITE 32, 1, 1, 1
