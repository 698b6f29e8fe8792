' RAY COLOUR takes 2 or 6 arguments
RAY COLOUR 1, 2, 3
