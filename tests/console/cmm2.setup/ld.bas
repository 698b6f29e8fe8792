Load "prog"
