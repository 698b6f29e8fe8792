' tests/web/loop.bas - a loop that never waits and never reads the keys:
' the page must stay responsive, and Stop or Esc must end it.
DO : LOOP
