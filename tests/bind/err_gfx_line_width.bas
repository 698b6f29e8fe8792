' LINE width outside -100..100
MODE 2
LINE 0, 0, 10, 10, 101
