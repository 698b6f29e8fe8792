' a name over the RP2350's 127 characters
KILL STRING$(128, "n")
