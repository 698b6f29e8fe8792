' RAY DEFINE type 0 (types are 1..31)
RAY DEFINE 0, 1, 2, 3
