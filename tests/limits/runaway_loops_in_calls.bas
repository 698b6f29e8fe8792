' Each level of a recursion opens a DO loop: the DO limit (20, counted over
' all calls) comes before the call limit.
SUB Level(n)
  DO
    Level n + 1
  LOOP
END SUB
Level 1
