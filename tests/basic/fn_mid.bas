PRINT MID$("abcdef", 2, 3); MID$("abcdef", 4); "|"; MID$("abc", 5); "|"; MID$("abc", 2, 0); "|"; MID$("abc", 2, 9)
