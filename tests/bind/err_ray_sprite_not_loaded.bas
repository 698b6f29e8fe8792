' RAY SPRITE from an empty sprite buffer
RAY SPRITE 0, 7, 1, 1
