' INPUT's prompt forms: "p"; adds "? ", "p", prints the prompt alone, no
' prompt prints "? "; what is typed is echoed (here from stdin)
INPUT "Name"; n$
INPUT "Age", a%
INPUT x
PRINT "n=";n$;" a=";a%;" x=";x
