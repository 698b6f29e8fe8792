' every operator of the firmware's table, with its precedence (AllCommands.h:
' ^ 0, * / \ MOD 1, + - 2, NOT INV 3, << >> 4, <> >= <= < > 5, = 6, AND OR XOR 7)
PRINT -8 >> 1; -1 << 63; &HFF AND -1; 5 OR -8; -1 XOR 3
PRINT 9223372036854775807 = -1; 3 <> 3.0; 2 >= 2; 2 <= 1
PRINT -7 MOD 3; 7 MOD -3; 7.9 MOD 3; -7 \ 2; 7.6 \ 2; 7 / 2
PRINT 2 ^ 3 ^ 2; -2 ^ 2; 2 + 3 * 4; (2 + 3) * 4; 10 - 2 - 3; 2 ^ -1
PRINT NOT 5 = 0; NOT 0 + 1; 1 + 2 = 3 AND 4 > 3; 3 OR 4 AND 0; 1 < 2 = 1
PRINT "abc" < "abd"; "B" > "a"; "ab" = "ab"; "" < "a"; "ab" + "cd"
PRINT INV 0; INV -1; 1 << 2 + 1; 6 XOR 3 AND 1
