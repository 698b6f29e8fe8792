' SEEK positions start at 1
OPEN "f" FOR RANDOM AS #1
SEEK #1, 0
