' SCHANGE$: the firmware's internal form of UCASE$ / LCASE$ / LEFT$ / RIGHT$
PRINT SCHANGE$(U, "abc Def"); " "; SCHANGE$(L, "ABC dEF")
PRINT SCHANGE$(E, "abcdef", 2); " "; SCHANGE$(R, "abcdef", 2); " "; SCHANGE$(R, "ab", 9)
ON ERROR SKIP
PRINT SCHANGE$(E, "abc")
PRINT MM.ERRMSG$
