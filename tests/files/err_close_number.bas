' CLOSE's file numbers are 1 to 10
CLOSE #0
