#!/bin/sh
# The manual's door snippets: the door set up both ways, opened over
# frames, walked through, closed and released; its printed states, the
# half-open door (the RUST door on the right, the corridor behind on the
# left of the centre) and the closed one, by frame hashes.
. "$(dirname "$0")/lib.sh"
"$RAYMITE" run --headless --screenshot "$OUT/doors-end.png" "$EXAMPLES/doors.bas" \
    > "$OUT/doors.out" 2>&1
expect "exit status" 0 "$?"
printf 'closed: cell 5 offset-1\nopen: offset 1\nwalked to x 6.499998093\nclosed again: offset-1\n' \
    > "$OUT/doors.want"
diff -u "$OUT/doors.want" "$OUT/doors.out" || fail "output differs"
golden doors-end "$OUT/doors-end.png"
"$RAYMITE" run --headless --frames 6 --screenshot "$OUT/doors-half.png" "$EXAMPLES/doors.bas" \
    > /dev/null 2>&1
expect "exit status at 6 frames" 0 "$?"
golden doors-half "$OUT/doors-half.png"
pixel_is "$OUT/doors-half.png" 200 120 FF5500
pixel_is "$OUT/doors-half.png" 140 120 00FF00
finish
