' MODE outside 1..3
MODE 4
