#!/bin/sh
# automap.bas (here, not in examples/: it writes A: and a flash slot, which
# limits.files forbids the examples): the RAY maze with its TILEMAP automap. Pixels worked
# out by hand from the program: the automap at x 268, y 4 in 4-pixel cells
# (the panel's white border at 266,2; wall type 1 white, type 2 cyan; open
# floor the panel's black), the goal's yellow dot at 309,37, and the
# player's red dot (a tile sprite, its black transparent) at cell x 1.5:
# 268 + INT(1.5 * 4) - 2 + 1 = 273, after six w presses (0.15 each) at
# INT(2.4 * 4) = 9: 276.
. "$(dirname "$0")/lib.sh"
export XDG_STATE_HOME="$OUT/automap-state" # the flash slot it fills
png="$OUT/automap.png"
"$RAYMITE" run --headless --keys "1:ESC" --screenshot "$png" "$E2E/automap.bas" \
    > "$OUT/automap.out" 2>&1
expect "exit status" 0 "$?"
expect "output" "" "$(cat "$OUT/automap.out")"
pixel_is "$png" 266 2 FFFFFF
pixel_is "$png" 269 5 FFFFFF
pixel_is "$png" 277 13 00FFFF
pixel_is "$png" 281 9 000000
pixel_is "$png" 309 37 FFFF00
pixel_is "$png" 273 9 FF0000
pixel_is "$png" 272 8 000000
"$RAYMITE" run --headless --keys "1:w 1:w 1:w 1:w 1:w 1:w 1:ESC" --screenshot "$png" \
    "$E2E/automap.bas" > "$OUT/automap.out" 2>&1
expect "exit status after moving" 0 "$?"
pixel_is "$png" 276 9 FF0000
pixel_is "$png" 273 9 000000
"$RAYMITE" run --headless --frames 600 "$E2E/automap.bas" > "$OUT/automap.out" 2>&1
expect "exit status with --frames 600" 0 "$?"
finish
