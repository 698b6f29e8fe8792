' The LCD builds (here the PicoCalc) have the HDMI build's FONT 3,
' Hom_16x24 (the firmware's Draw.c: arial_bold 16x16 on VGA only).
FONT 3
PRINT MM.FONTWIDTH; MM.FONTHEIGHT
FONT 6
PRINT MM.FONTWIDTH; MM.FONTHEIGHT
