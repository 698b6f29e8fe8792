#!/bin/sh
# The manual's Quick Start: turns and moves on scripted keys and ends on
# ESC; the last frame is the 4x4 room seen from near its east wall after
# turning left, guarded by its hash. Without ESC, --frames ends it.
. "$(dirname "$0")/lib.sh"
# keys all at tick 1: queued in order, one taken a frame
"$RAYMITE" run --headless --keys "1:a 1:a 1:a 1:a 1:a 1:a 1:a 1:a 1:s 1:s 1:ESC" \
    --screenshot "$OUT/quickstart.png" "$EXAMPLES/quickstart.bas" > "$OUT/quickstart.out" 2>&1
expect "exit status" 0 "$?"
expect "output" "" "$(cat "$OUT/quickstart.out")"
golden quickstart "$OUT/quickstart.png"
"$RAYMITE" run --headless --frames 100 "$EXAMPLES/quickstart.bas" > "$OUT/quickstart.out" 2>&1
expect "exit status with --frames" 0 "$?"
finish
