#!/bin/sh
# ESC ends the demo cleanly, wherever it is: GOTO Done out of the FOR
# inside the two DO loops, RAY CLOSE, FRAMEBUFFER CLOSE, the goodbye line.
. "$(dirname "$0")/lib.sh"
"$RAYMITE" run --headless --keys "90:ESC" "$EXAMPLES/demo.bas" > "$OUT/demo_esc.out" 2>&1
expect "exit status" 0 "$?"
expect "output" "Demo ended" "$(cat "$OUT/demo_esc.out")"
finish
