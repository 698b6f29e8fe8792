' a command that needs the raycaster before anything opened it
RAY MOVE 1
