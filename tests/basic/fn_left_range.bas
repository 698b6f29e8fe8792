PRINT LEFT$("abc", -1)
