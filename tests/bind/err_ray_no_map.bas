' RAY MOVE with a camera but no map
RAY CAMERA 1, 1, 0
RAY MOVE 0.5
