' a floor colour outside 0..15
RAY COLOUR 16, 0
