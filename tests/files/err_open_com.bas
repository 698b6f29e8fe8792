' serial ports need the device
OPEN "COM1:9600" AS #1
