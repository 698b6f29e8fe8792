' GOSUB without RETURN, again and again: Too many nested GOSUB.
n = 0
Again:
n = n + 1
GOSUB Again
