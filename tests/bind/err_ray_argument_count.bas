' too many / too few arguments: Argument count
RAY CAMERA 1, 2, 3, 4, 5
