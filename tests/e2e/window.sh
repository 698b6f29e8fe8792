#!/bin/sh
# The real SDL window under Xvfb: raymite --window runs gameloop.bas, the
# window gets keys through the X server (xdotool: 8 x w, F12, ESC) as a
# user's would, F12 saves a screenshot, ESC ends the program. Checks: the
# window exists and is resized to MODE 2 at scale 3 (960 x 720), the
# camera moved by the 8 key presses, the screenshot shows the minimap and
# the closed door ahead, exit status 0. Skips (77) without xvfb-run or
# xdotool.
. "$(dirname "$0")/lib.sh"
if [ "${1:-}" != inner ]; then
    for tool in xvfb-run xdotool; do
        command -v $tool > /dev/null 2>&1 || { echo "SKIP: $tool is not installed"; exit 77; }
    done
    exec xvfb-run -a -s "-noreset -screen 0 1280x1024x24" sh "$0" inner
fi
dir="$OUT/window"
rm -rf "$dir"
mkdir -p "$dir"
cd "$dir" || exit 1
"$RAYMITE" run --window "$EXAMPLES/gameloop.bas" > run.out 2> run.err &
pid=$!
wid=$(timeout 20 xdotool search --sync --name '^raymite$' | head -1)
[ -n "$wid" ] || { fail "no raymite window appeared"; kill "$pid"; finish; }
xdotool windowfocus --sync "$wid"
sleep 0.5
for i in 1 2 3 4 5 6 7 8; do xdotool key --delay 80 w; done
sleep 0.5
geometry=$(xdotool getwindowgeometry "$wid" | sed -n 's/ *Geometry: //p')
xdotool key F12
sleep 0.5
xdotool key Escape
# the watchdog's output away from CTest's pipe, or CTest waits out its
# sleep after the test has ended
( sleep 20; kill "$pid" 2> /dev/null ) > /dev/null 2>&1 &
watchdog=$!
wait "$pid"
expect "exit status" 0 "$?"
kill "$watchdog" 2> /dev/null
expect "window size" 960x720 "$geometry"
x=$(sed -n 's/^camera at \([0-9.]*\), 1.5$/\1/p' run.out)
awk -v x="$x" 'BEGIN { exit !(x > 2.69 && x < 2.71) }' || fail "camera x '$x' (8 x 0.15 from 1.5)"
grep -q 'screenshot saved to ./raymite-0001.png' run.err || fail "no screenshot notice: $(cat run.err)"
shot=raymite-0001.png
if [ -f "$shot" ]; then
    expect "screenshot size" "320 240" "$("$PROBE" png "$shot" size)"
    pixel_is "$shot" 1 1 005500
    pixel_is "$shot" 2 2 00FF00
    door=$("$PROBE" png "$shot" pixel 160 120)
    [ "$door" = FFFF00 ] || [ "$door" = FFAA00 ] || fail "no door at the centre: $door"
else
    fail "no screenshot file"
fi
finish
