' a number where the map array belongs
RAY MAP 2, 2, 5
