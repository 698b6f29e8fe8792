' a wall type string longer than one character
RAY DEFINE "12", 1, 2, 3
