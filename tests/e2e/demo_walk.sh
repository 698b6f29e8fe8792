#!/bin/sh
# The demo's walk through the door, from the program's own state: a copy of
# examples/demo.bas prints RAY(CAMX) and RAY(DOOR 30, 23) after every
# frame (the 400th ends the run before its line). The door must animate
# open (0 < offset < 1, then 1), the camera must cross x = 30 only while
# the door is fully open (out and back: twice), the door must close and
# release its slot (-1) after the camera came back, and the sequence must
# start over at the start position after its 357 frames.
. "$(dirname "$0")/lib.sh"
prog="$OUT/demo_walk.bas"
sed 's/^            DrawFrame$/            DrawFrame\n            PRINT "F"; RAY(CAMX); " "; RAY(DOOR 30, 23)/' \
    "$EXAMPLES/demo.bas" > "$prog"
expect "instrumented frames" 1 "$(grep -c 'PRINT "F"' "$prog")"
"$RAYMITE" run --headless --frames 400 "$prog" > "$OUT/demo_walk.out" 2> "$OUT/demo_walk.err"
expect "exit status" 0 "$?"
[ -s "$OUT/demo_walk.err" ] && fail "stderr: $(cat "$OUT/demo_walk.err")"
awk '
$1 == "F" {
    n++; x = $2 + 0; d = $3 + 0
    if (d > 0 && d < 1) half++
    if (d == 1 && !open_at) open_at = n
    if (n > 1 && ((px < 30 && x >= 30) || (px >= 30 && x < 30))) {
        cross++
        if (d != 1 || pd != 1) bad++
    }
    if (open_at && d == -1 && !closed_at) closed_at = n
    if (n == 357) end_x = x
    if (n == 358) restart_x = x
    if (x > maxx) maxx = x
    px = x; pd = d
}
END {
    printf "frames %d half %d open %d cross %d bad %d closed %d restart %s max %.1f\n",
        n, (half > 0), (open_at > 0), cross, bad + 0, (closed_at > open_at), restart_x, maxx
}' "$OUT/demo_walk.out" > "$OUT/demo_walk.summary"
expect "walk" "frames 399 half 1 open 1 cross 2 bad 0 closed 1 restart 25.5 max 32.7" \
    "$(cat "$OUT/demo_walk.summary")"
finish
