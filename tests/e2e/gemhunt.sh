#!/bin/sh
# examples/gemhunt.bas, the RAY game with a TILEMAP automap, HUD sprites
# and a gamepad: the pad on channel 3 walks the ring corridor (UP along
# row 1 past the gem at cell 6,1; RIGHT turns 90 degrees, 18 frames of 5;
# down column 10 past 10,6; turn; along row 10 to 4,10), so the three
# gems are found in that order and the game ends by itself. The last
# frame: the automap's walls in their tile colours at the cells the
# level's DATA gives (green type 1, red type 2), no gem tile left, three
# yellow HUD icons at x = 4, 12, 20 from the bottom. START and ESC quit.
. "$(dirname "$0")/lib.sh"
cd "$OUT" || exit 1
export XDG_STATE_HOME="$OUT/gemhunt-state"
pad="1:PAD3.UP*100 101:PAD3.RIGHT*18 119:PAD3.UP*100 219:PAD3.RIGHT*18 237:PAD3.UP*100"
"$RAYMITE" run --headless --frames 600 --keys "$pad" --screenshot "$OUT/gemhunt.png" \
    "$EXAMPLES/gemhunt.bas" > "$OUT/gemhunt.out" 2>&1
expect "exit status" 0 "$?"
expect "first gem" "gem 1 at 6, 1" "$(sed -n 1p "$OUT/gemhunt.out" | sed 's/ frame.*//')"
expect "second gem" "gem 2 at 10, 6" "$(sed -n 2p "$OUT/gemhunt.out" | sed 's/ frame.*//')"
expect "third gem" "gem 3 at 4, 10" "$(sed -n 3p "$OUT/gemhunt.out" | sed 's/ frame.*//')"
expect "the end" "All 3 gems found in" "$(sed -n 4p "$OUT/gemhunt.out" | sed 's/ [0-9]* frames$//')"
# automap at (268, 4), 4 pixels a cell: the centre pixel (+1) of a cell
cell_is() { pixel_is "$OUT/gemhunt.png" $((268 + $1 * 4 + 1)) $((4 + $2 * 4 + 1)) "$3"; }
cell_is 0 0 00FF00
cell_is 11 0 00FF00
cell_is 5 11 00FF00
cell_is 2 2 FF0000
cell_is 9 5 FF0000
cell_is 4 4 00FF00
cell_is 7 7 00FF00
for g in "6 1" "10 6" "4 10"; do
    set -- $g
    got=$("$PROBE" png "$OUT/gemhunt.png" pixel $((268 + $1 * 4 + 1)) $((4 + $2 * 4 + 1)))
    [ "$got" != FFFF00 ] || fail "gem tile at $1,$2 still shown"
done
for x in 6 14 22; do pixel_is "$OUT/gemhunt.png" "$x" 232 FFFF00; done
[ "$("$PROBE" png "$OUT/gemhunt.png" pixel 30 232)" != FFFF00 ] || fail "a fourth HUD icon"
# quitting: START on the pad, ESC on the keyboard, after a few steps
"$RAYMITE" run --headless --frames 600 --keys "20:PAD3.START" "$EXAMPLES/gemhunt.bas" \
    > "$OUT/gemhunt-start.out" 2>&1
expect "START exit status" 0 "$?"
expect "START quits" "Gems found: 0" "$(cat "$OUT/gemhunt-start.out")"
"$RAYMITE" run --headless --frames 600 --keys "1:w 1:w 1:w 1:d 1:ESC" "$EXAMPLES/gemhunt.bas" \
    > "$OUT/gemhunt-esc.out" 2>&1
expect "ESC exit status" 0 "$?"
expect "ESC quits" "Gems found: 0" "$(cat "$OUT/gemhunt-esc.out")"
finish
