' MATH() statistics and vector functions over integer and float arrays
DIM a(4) = (3, 1, 4, 1, 5)
DIM b%(5) = (2, 7, 1, 8, 2, 8)
DIM i%
PRINT MATH(SUM a()); MATH(MEAN a()); MATH(MEDIAN a()); MATH(SD a())
PRINT MATH(SUM b%()); MATH(MEAN b%()); MATH(MEDIAN b%()); MATH(SD b%())
PRINT MATH(MAX a(), i%); i%; MATH(MIN a(), i%); i%
PRINT MATH(MAX b%(), i%); i%; MATH(MIN b%())
DIM x(2) = (1, 2, 3), y(2) = (4, 5, 6)
PRINT MATH(MAGNITUDE x()); MATH(DOTPRODUCT x(), y())
DIM p(4) = (1, 2, 3, 4, 5), q%(4) = (2, 4, 5, 4, 5)
PRINT MATH(CORREL p(), q%())
DIM t(1, 1) = (10, 20, 30, 40)
PRINT MATH(CHI t())
DIM w(7) = (0, 1, 2, 1, -1, -2, 3, 4)
PRINT MATH(CROSSING w()); MATH(CROSSING w(), 0, -1); MATH(CROSSING w(), 1.5); MATH(CROSSING w(), 0, 1, 2)
PRINT MATH(ATAN3 -1, -1); MATH(ATAN3 1, 1); MATH(LOG10 1000); MATH(COSH 1); MATH(SINH 1); MATH(TANH 1)
OPTION ANGLE DEGREES
PRINT MATH(ATAN3 -1, 0)
