' RAY RENDER in the 1-bit boot mode names the modes that work
DIM INTEGER m%(3)
RAY MAP 2, 2, m%()
RAY RENDER
