' TEXT justification letters that mean nothing
MODE 2
TEXT 0, 0, "x", "QZ"
