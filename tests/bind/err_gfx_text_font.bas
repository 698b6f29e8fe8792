' TEXT with an empty font slot
MODE 2
TEXT 0, 0, "x", , 12
