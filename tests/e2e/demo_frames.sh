#!/bin/sh
# Frames of examples/demo.bas, headless: the minimap (its MYRTLE border at
# 3 and 68 / 3 and 61 for the 57x51 map at size 64, a GREEN wall in the
# top-left cell, the white player dot at the start cell with its heading
# line pointing east, later west, and the sprites as yellow dots), the
# white crosshair at the centre, and golden hashes of a few frames as
# regression guards.
. "$(dirname "$0")/lib.sh"
for n in 5 36 50 137 300; do
    "$RAYMITE" run --headless --frames $n --screenshot "$OUT/demo-$n.png" \
        "$EXAMPLES/demo.bas" > "$OUT/demo-$n.out" 2>&1
    expect "exit status at $n frames" 0 "$?"
    golden "demo-$n" "$OUT/demo-$n.png"
done
f="$OUT/demo-5.png"
expect "size" "320 240" "$("$PROBE" png "$f" size)"
for xy in "3 10" "68 10" "10 3" "10 61"; do
    pixel_is "$f" $xy 005500
done
pixel_is "$f" 4 4 00FF00
pixel_is "$f" 32 30 FFFFFF
pixel_is "$f" 34 30 FFFFFF
pixel_is "$f" 30 30 000000
for xy in "160 120" "154 120" "166 120" "160 114" "160 126"; do
    pixel_is "$f" $xy FFFFFF
    pixel_is "$OUT/demo-137.png" $xy FFFFFF
done
# frame 137: walking back west at (26.9, 23.7), heading 180; the two
# sprites behind the start are YELLOW dots ahead of the player
f="$OUT/demo-137.png"
pixel_is "$f" 34 30 FFFFFF
pixel_is "$f" 32 30 FFFFFF
pixel_is "$f" 36 30 000000
pixel_is "$f" 28 30 FFFF00
pixel_is "$f" 29 30 FFFF00
finish
