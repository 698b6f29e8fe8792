' FONT with an empty font slot
FONT 10
