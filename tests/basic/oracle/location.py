#!/usr/bin/env python3
"""Independent oracle for tests/basic/lib_location: local sidereal time
(hours) by Meeus (12.4) from the Julian date python's calendar gives
(proleptic Gregorian ordinal + 1721424.5)."""
from datetime import datetime


def lst(y, mo, d, h, mi, s, lon):
    jd = datetime(y, mo, d, h, mi, s).toordinal() + 1721424.5 + (h * 3600 + mi * 60 + s) / 86400.0
    dd = jd - 2451545.0
    t = dd / 36525.0
    g = 280.46061837 + 360.98564736629 * dd + 0.000387933 * t * t - t ** 3 / 38710000.0
    return ((g + lon) % 360.0) / 15.0


for args in [(2025, 12, 25, 22, 30, 0, 151.21), (1987, 4, 10, 19, 21, 0, 0.0),
             (2000, 1, 1, 12, 0, 0, -0.1278), (2024, 6, 30, 3, 5, 9, -122.42),
             (2031, 2, 28, 0, 0, 59, 180.0)]:
    print("%.6f" % lst(*args))
