' MM.INFO(STACK): a model of the stack pointer, below the top of the
' RP2350's SRAM and falling by 128 bytes a call level
PRINT HEX$(MM.INFO(STACK))
SUB s
  PRINT HEX$(MM.INFO(STACK))
END SUB
s
PRINT MM.INFO(STACK) - MM.INFO(HEAP) > 0
