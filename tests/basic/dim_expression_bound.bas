CONST W = 3, H = 2
DIM INTEGER world%(W * H - 1)
world%(5) = 1
PRINT BOUND(world%())
