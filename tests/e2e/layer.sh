#!/bin/sh
# What the screen shows: the layer L composited over N with its
# transparent colour (VGA/HDMI builds), in the frame presented at the end
# of the tick (PAUSE 20) — program end closes the layer, as on the device,
# so the screen shows N alone afterwards; N itself is never merged.
. "$(dirname "$0")/lib.sh"
cat > "$OUT/layer.bas" <<'BAS'
MODE 2
CLS RGB(BLUE)
FRAMEBUFFER LAYER 0
FRAMEBUFFER WRITE L
BOX 10, 10, 20, 20, 0, , RGB(RED)
FRAMEBUFFER WRITE N
PRINT @(0, 200) HEX$(PIXEL(15, 15))
PAUSE 20
BAS
"$RAYMITE" run --headless --screenshot "$OUT/layer.png" "$OUT/layer.bas" > "$OUT/layer.out" 2>&1
expect "exit status" 0 "$?"
expect "N under the layer" FF "$(cat "$OUT/layer.out")"
pixel_is "$OUT/layer.png" 15 15 FF0000
pixel_is "$OUT/layer.png" 5 5 0000FF
pixel_is "$OUT/layer.png" 200 200 0000FF
finish
