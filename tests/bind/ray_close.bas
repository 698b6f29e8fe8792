' RAY CLOSE frees everything; it is safe when closed and twice, and a
' later RAY MAP / CAMERA opens a fresh state with the defaults
DIM INTEGER m%(3)
RAY MAP 2, 2, m%()
RAY DEFINE 1, 8, 8, 8
RAY CLOSE
RAY CLOSE
RAY CAMERA 1, 1, 0
PRINT RAY(CAMX); RAY(DEFINE 1, 0)
RAY CLOSE
RAY MAP 2, 2, m%()
PRINT RAY(MAPW); RAY(CAMX); RAY(CAMA)
