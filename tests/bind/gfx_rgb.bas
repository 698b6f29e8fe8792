' RGB(r, g, b) and RGB(name) with every colour word of the spec, any case
PRINT RGB(255, 128, 1); RGB(0, 0, 0); HEX$(RGB(1, 2, 3))
PRINT HEX$(RGB(BLACK)); " "; HEX$(RGB(BLUE)); " "; HEX$(RGB(MYRTLE)); " "; HEX$(RGB(COBALT))
PRINT HEX$(RGB(MIDGREEN)); " "; HEX$(RGB(CERULEAN)); " "; HEX$(RGB(GREEN)); " "; HEX$(RGB(CYAN))
PRINT HEX$(RGB(RED)); " "; HEX$(RGB(MAGENTA)); " "; HEX$(RGB(RUST)); " "; HEX$(RGB(FUCHSIA))
PRINT HEX$(RGB(BROWN)); " "; HEX$(RGB(LILAC)); " "; HEX$(RGB(YELLOW)); " "; HEX$(RGB(WHITE))
PRINT HEX$(RGB(GRAY)); " "; HEX$(RGB(grey)); " "; HEX$(RGB(LightGray)); " "; HEX$(RGB(LIGHTGREY))
PRINT HEX$(RGB(ORANGE)); " "; HEX$(RGB(PINK)); " "; HEX$(RGB(GOLD)); " "; HEX$(RGB(SALMON)); " "; HEX$(RGB(BEIGE))
