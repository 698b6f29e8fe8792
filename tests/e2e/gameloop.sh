#!/bin/sh
# The manual's Typical Game Loop: walk east along y = 1.5 to the closed
# door at (5, 1), SPACE casts a ray, sees the door within 2 cells and
# opens it, walk on through it, turn right towards the two sprites; ESC
# ends the loop. Sprites come from gameloop.spr beside the program (SPRITE
# LOAD is relative to its folder, so the run starts elsewhere). The minimap (2, 2, 48) shows the open door
# as black and the camera past it; the last frame is guarded by its hash.
. "$(dirname "$0")/lib.sh"
# All keys at tick 1: the script queues them in order and the loop, which
# never pauses, takes one a frame, so the run is some 50 frames long.
keys=""
for i in $(seq 1 16); do keys="$keys 1:w"; done
keys="$keys 1:SPACE"
for i in $(seq 1 20); do keys="$keys 1:w"; done
for i in $(seq 1 10); do keys="$keys 1:d"; done
keys="$keys 1:ESC"
cd "$OUT" || exit 1
"$RAYMITE" run --headless --keys "$keys" --screenshot "$OUT/gameloop.png" \
    "$EXAMPLES/gameloop.bas" > "$OUT/gameloop.out" 2>&1
expect "exit status" 0 "$?"
expect "door" "opened the door at 5, 1" "$(sed -n 1p "$OUT/gameloop.out")"
x=$(sed -n 's/^camera at \([0-9.]*\),.*/\1/p' "$OUT/gameloop.out")
awk -v x="$x" 'BEGIN { exit !(x > 5.5 && x < 9) }' || fail "camera x '$x' is not past the door"
golden gameloop "$OUT/gameloop.png"
# map 10 x 8 at size 48: 4.8 pixels a cell from (2, 2); border MYRTLE
pixel_is "$OUT/gameloop.png" 1 1 005500
pixel_is "$OUT/gameloop.png" 2 2 00FF00
pixel_is "$OUT/gameloop.png" 28 9 000000
finish
