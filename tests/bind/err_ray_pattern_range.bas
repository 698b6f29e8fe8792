' a pattern outside 0..31
RAY COLOUR 1, 2, 3, 4, 5, 32
