' MM.INFO properties only the device can answer (pins, peripherals,
' network, its memory map) give one clear error naming them; a name the
' firmware does not know stays "Invalid syntax" (its own text)
SUB try(p$)
  ON ERROR SKIP
  x$ = EVAL("MM.INFO$(" + p$ + ")")
  PRINT p$; ": "; MM.ERRMSG$
END SUB
try "ADC"
try "ADC DMA"
try "PIN 4"
try "USB VID 1"
try "IP ADDRESS"
try "SYSTICK"
try "FONT ADDRESS 1"
try "PWM DUTY 0, 0"
try "NOSUCH"
try "HRES"
