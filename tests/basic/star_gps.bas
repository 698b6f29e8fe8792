' STAR reads the live fix of a GPS module on the device's pins
ON ERROR SKIP : STAR MOON alt, az : PRINT MM.ERRMSG$
ON ERROR SKIP : STAR "Aldebaran", alt, az, ra, dec : PRINT MM.ERRMSG$
