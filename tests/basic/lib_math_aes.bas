' MATH AES128 and LONGSTRING AES128: FIPS-197 appendix C.1 (ECB) and
' NIST SP 800-38A F.2.1 (CBC) / F.5.1 (CTR) vectors; expected output from
' python3's cryptography package
FUNCTION hx$(a%(), n)
  LOCAL i, s$
  FOR i = 0 TO n - 1 : s$ = s$ + LCASE$(HEX$(a%(i), 2)) : NEXT
  hx$ = s$
END FUNCTION
SUB fillin(a%(), h$)
  LOCAL i
  FOR i = 0 TO LEN(h$) / 2 - 1 : a%(i) = VAL("&H" + MID$(h$, 2 * i + 1, 2)) : NEXT
END SUB
DIM k%(15), p%(15), c%(15), d%(15)
fillin k%(), "000102030405060708090a0b0c0d0e0f"
fillin p%(), "00112233445566778899aabbccddeeff"
MATH AES128 ENCRYPT ECB k%(), p%(), c%()
PRINT hx$(c%(), 16)
MATH AES128 DECRYPT ECB k%(), c%(), d%()
PRINT hx$(d%(), 16)
' CBC, two blocks, an explicit IV: the output starts with the IV
DIM k2%(15), iv%(15), p2%(31), c2%(47), d2%(31)
fillin k2%(), "2b7e151628aed2a6abf7158809cf4f3c"
fillin iv%(), "000102030405060708090a0b0c0d0e0f"
fillin p2%(), "6bc1bee22e409f96e93d7e117393172aae2d8a571e03ac9c9eb76fac45af8e51"
MATH AES128 ENCRYPT CBC k2%(), p2%(), c2%(), iv%()
PRINT hx$(c2%(), 48)
MATH AES128 DECRYPT CBC k2%(), c2%(), d2%()
PRINT hx$(d2%(), 32)
' CTR with float arrays for the counter and the output
DIM ctr(15), fo(47)
FOR i = 0 TO 15 : ctr(i) = 240 + i : NEXT
MATH AES128 ENCRYPT CTR k2%(), p2%(), fo(), ctr()
FOR i = 16 TO 47 : PRINT LCASE$(HEX$(fo(i), 2)); : NEXT : PRINT
' strings: key$, plain$ and cipher$ (IN and OUT are PIO commands at a statement start, as on the firmware)
key$ = "" : FOR i = 0 TO 15 : key$ = key$ + CHR$(i) : NEXT
plain$ = "" : FOR i = 0 TO 15 : plain$ = plain$ + CHR$(i * 17) : NEXT
cipher$ = ""
MATH AES128 ENCRYPT ECB key$, plain$, cipher$
PRINT LEN(cipher$); " ";
FOR i = 1 TO 16 : PRINT LCASE$(HEX$(ASC(MID$(cipher$, i, 1)), 2)); : NEXT : PRINT
' random IV (CTR): decrypting gives the text back
msg$ = "sixteen byte msg"
enc$ = "" : dec$ = ""
MATH AES128 ENCRYPT CTR key$, msg$, enc$
MATH AES128 DECRYPT CTR key$, enc$, dec$
PRINT LEN(enc$); " "; dec$
' LONGSTRING AES128, CBC with the same vectors
DIM ls%(8), lo%(8), lb%(8)
FOR i = 0 TO 31 : LONGSTRING APPEND ls%(), CHR$(p2%(i)) : NEXT
LONGSTRING AES128 ENCRYPT CBC k2%(), ls%(), lo%(), iv%()
PRINT LLEN(lo%()); " ";
FOR i = 0 TO 47 : PRINT LCASE$(HEX$(LGETBYTE(lo%(), i), 2)); : NEXT : PRINT
LONGSTRING AES128 DECRYPT CBC k2%(), lo%(), lb%()
PRINT LCOMPARE(lb%(), ls%()); LLEN(lb%())
' errors
DIM k15%(14), bad%(15), p17%(16), lsm%(2)
ON ERROR SKIP : MATH AES128 ENCRYPT ECB k15%(), p%(), c%() : PRINT MM.ERRMSG$
ON ERROR SKIP : MATH AES128 ENCRYPT ECB k%(), p17%(), c%() : PRINT MM.ERRMSG$
ON ERROR SKIP : MATH AES128 ENCRYPT CBC k%(), p%(), c%() : PRINT MM.ERRMSG$
bad%(3) = 256
ON ERROR SKIP : MATH AES128 ENCRYPT ECB bad%(), p%(), c%() : PRINT MM.ERRMSG$
ON ERROR SKIP : MATH AES128 ENCRYPT ECB k%(), bad%(), c%() : PRINT MM.ERRMSG$
ON ERROR SKIP : MATH AES128 ENCRYPT ECB k%(), p%(), c%(), iv%() : PRINT MM.ERRMSG$
ON ERROR SKIP : MATH AES128 ENCRYPT XYZ k%(), p%(), c%() : PRINT MM.ERRMSG$
ON ERROR SKIP : MATH AES128 ENCRYPT CBC k%(), p%(), d2%(), k15%() : PRINT MM.ERRMSG$
ON ERROR SKIP : LONGSTRING AES128 ENCRYPT CBC k%(), ls%(), lsm%() : PRINT MM.ERRMSG$
