' MM.INFO(PINNO GPn): the physical pin of GPn on the RP2350A Pico 2 pinout
' (GP0 pin 1, GP1 pin 2, GP2 pin 4 ... GP15 pin 20, GP22 pin 29, GP28 pin 34)
Print MM.Info(PinNo GP1); MM.Info(PINNO gp28); MM.Info(pinno "GP15")
a$="GP22" : Print MM.INFO(PINNO a$)
On Error Skip : Print MM.INFO(PINNO GP30) : Print MM.ErrMsg$
On Error Skip : Print MM.INFO(PINNO GP23) : Print MM.ErrMsg$
On Error Skip : Print MM.INFO(PINNO "X1") : Print MM.ErrMsg$
