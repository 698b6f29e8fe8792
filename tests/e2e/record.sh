#!/bin/sh
# --record writes the presented frames as an animated GIF at the
# program's pace: decoded back, it has the display's size (times --scale),
# its last frame equals the --screenshot of the same run, and its delays
# add up to the run's virtual time (60 frames of the demo with PAUSE 50 and
# the walk: about 3.2 s). A GIF that cannot be written is refused at once.
. "$(dirname "$0")/lib.sh"
"$RAYMITE" run --headless --frames 60 --record "$OUT/demo.gif" --screenshot "$OUT/rec.png" \
    "$EXAMPLES/demo.bas" > /dev/null 2>&1
expect "exit status" 0 "$?"
set -- $("$PROBE" gif "$OUT/demo.gif" info)
expect "gif size" "320 240" "$2 $3"
[ "$1" -ge 2 ] && [ "$1" -le 60 ] || fail "gif frames $1 (identical frames merge, 60 at most)"
[ "$4" -ge 300 ] && [ "$4" -le 340 ] || fail "gif total delay $4 cs"
last=$(($1 - 1))
expect "last gif frame = screenshot" "$("$PROBE" png "$OUT/rec.png" hash)" \
    "$("$PROBE" gif "$OUT/demo.gif" hash $last)"
"$RAYMITE" run --headless --frames 3 --scale 2 --record "$OUT/demo2.gif" "$EXAMPLES/demo.bas" \
    > /dev/null 2>&1
expect "exit status with --scale 2" 0 "$?"
set -- $("$PROBE" gif "$OUT/demo2.gif" info)
expect "gif size at --scale 2" "640 480" "$2 $3"
"$RAYMITE" run --headless --frames 3 --record "$OUT/no/such/dir/x.gif" "$EXAMPLES/demo.bas" \
    > "$OUT/rec.out" 2>&1
expect "exit status for an unwritable GIF" 2 "$?"
grep -q "x.gif" "$OUT/rec.out" || fail "no message naming the GIF: $(cat "$OUT/rec.out")"
finish
