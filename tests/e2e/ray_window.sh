#!/bin/sh
# Issue 16's "Done when" in the window under Xvfb, with real key presses
# (xdotool): a RAY program typed in lower case with AUTOSAVE (Ctrl-Z) fails
# at line 9 with the firmware's "Divide by zero"; EDIT opens at that line
# (the window's MODE 2 has 53 columns, so the editor works in MODE 1 as
# the firmware's does, and gives MODE 2 back); End, Backspace, "2" fix it;
# F2 saves and runs it; Ctrl-C (the window's break key) stops it; a PRINT
# of its variables and RAY(MAPW) at the prompt; F12 saves a screenshot:
# MODE 2's 320 x 240 with the render on it: the camera stands in the
# middle of a 4 x 4 room, so a wall fills the centre of the view (not the
# black of an empty screen); CONTINUE, Ctrl-C again, LIST; Ctrl-D ends
# raymite. The expected texts are written by hand from the firmware's
# messages. Skips (77) without xvfb-run/xdotool.
. "$(dirname "$0")/lib.sh"
if [ "${1:-}" != inner ]; then
    for tool in xvfb-run xdotool; do
        command -v $tool > /dev/null 2>&1 || { echo "SKIP: $tool is not installed"; exit 77; }
    done
    exec xvfb-run -a -s "-noreset -screen 0 1280x1024x24" sh "$0" inner
fi
dir="$OUT/ray_window"
rm -rf "$dir"
mkdir -p "$dir"
cd "$dir" || exit 1
export XDG_STATE_HOME="$dir/state" XDG_CONFIG_HOME="$dir/config" XDG_DATA_HOME="$dir/data"
"$RAYMITE" --window < /dev/null > run.out 2> run.err &
pid=$!
wid=$(timeout 20 xdotool search --sync --name '^raymite$' | head -1)
[ -n "$wid" ] || { fail "no raymite window appeared"; kill "$pid"; finish; }
( sleep 90; kill "$pid" 2> /dev/null ) > /dev/null 2>&1 &
watchdog=$!
xdotool windowfocus --sync "$wid"
sleep 0.5
line() { xdotool type --delay 40 "$1"; xdotool key Return; sleep 0.2; }
line 'autosave'
line 'MODE 2'
line 'dim Integer m%(15)'
line 'm%() = 1,1,1,1, 1,0,0,1, 1,0,0,1, 1,1,1,1'
line 'ray Map 4, 4, m%()'
line 'ray Camera 2.5, 2.5, 0, 66'
line 'z = 0'
line 'n = 0'
line 'do'
line 't = 1 / z'
line 'ray Turn t'
line 'ray Render'
line 'n = n + 1'
line 'loop'
xdotool key ctrl+z
sleep 0.3
line 'run'
sleep 0.5
line 'edit'
sleep 0.5
xdotool key --delay 80 End BackSpace
xdotool type --delay 80 '2'
xdotool key F2
sleep 1.5
xdotool key ctrl+c
sleep 0.5
line 'print n > 0; ray(mapw); t'
sleep 0.3
xdotool key F12
sleep 0.5
line 'continue'
sleep 1
xdotool key ctrl+c
sleep 0.5
line 'print n > 1'
line 'list'
xdotool key ctrl+d
wait "$pid"
expect "exit status" 0 "$?"
kill "$watchdog" 2> /dev/null
grep -qx '\[9\] t = 1 / z' run.out || fail "the first run did not fail at line 9: $(cat run.out)"
expect "Divide by zero errors" 1 "$(grep -c '^Error : Divide by zero$' run.out)"
grep -qx ' 1 4 0.5' run.out || fail "the prompt after Ctrl-C did not see n, RAY(MAPW), t"
grep -qx 'Error : Raycaster not initialised' run.out && fail "the break closed the raycaster"
grep -qx 't = 1 / 2' run.out || fail "LIST does not show the fixed line"
grep -qx 'Ray Render' run.out || fail "LIST does not show the program in Title case"
[ -f raymite-0001.png ] || { fail "no screenshot"; finish; }
expect "screenshot size (MODE 2)" "320 240" "$("$PROBE" png raymite-0001.png size)"
c=$("$PROBE" png raymite-0001.png pixel 160 120)
[ "$c" != 000000 ] || fail "no wall at the centre of the view"
finish
