' headless, a MSGBOX that no scripted click can answer is an error, not a hang
MODE 2
PRINT "before"
r = MSGBOX("Wait", "OK")
