#!/bin/sh
# FM (the file manager) in the real SDL window under Xvfb: raymite
# --window with no program, "FM" Return typed through the X server
# (xdotool), Down (the selection to the second entry), F12 saves a
# screenshot, ESC leaves FM, Ctrl-D ends raymite (status 0). The screenshot
# is checked against the layout counted by hand for MODE 1's 640 x 480 in
# 8 x 12 cells (80 x 40): the left panel is 39 cells wide, the divider in
# cell 39, the right panel from cell 40; row 1 the headers (active black on
# cyan, inactive black on white), rows 2.. the entries, the selection on
# cyan in the active panel and on white in the other, the status line in
# row 39 in yellow, the divider cyan. Skips (77) without xvfb-run/xdotool.
. "$(dirname "$0")/lib.sh"
if [ "${1:-}" != inner ]; then
    for tool in xvfb-run xdotool; do
        command -v $tool > /dev/null 2>&1 || { echo "SKIP: $tool is not installed"; exit 77; }
    done
    exec xvfb-run -a -s "-noreset -screen 0 1280x1024x24" sh "$0" inner
fi
dir="$OUT/fm_window"
rm -rf "$dir"
mkdir -p "$dir/data/raymite/A/sub"
cd "$dir" || exit 1
printf 'PRINT "hello"\n' > data/raymite/A/hello.bas
printf 'text\n' > data/raymite/A/notes.txt
export XDG_STATE_HOME="$dir/state" XDG_CONFIG_HOME="$dir/config" XDG_DATA_HOME="$dir/data"
"$RAYMITE" --window < /dev/null > run.out 2> run.err &
pid=$!
wid=$(timeout 20 xdotool search --sync --name '^raymite$' | head -1)
[ -n "$wid" ] || { fail "no raymite window appeared"; kill "$pid"; finish; }
xdotool windowfocus --sync "$wid"
sleep 0.5
xdotool type --delay 60 'FM'
xdotool key Return
sleep 0.5
xdotool key Down
sleep 0.3
xdotool key F12
sleep 0.5
xdotool key Escape
sleep 0.3
( sleep 20; kill "$pid" 2> /dev/null ) > /dev/null 2>&1 &
watchdog=$!
xdotool key ctrl+d
wait "$pid"
expect "exit status" 0 "$?"
kill "$watchdog" 2> /dev/null
png=raymite-0001.png
[ -f "$png" ] || { fail "no screenshot"; finish; }
# backgrounds in cells that hold a space: cell 30 of the left panel, cell
# 70 of the right one (centre pixel x = 8 * cell + 4, y = 12 * row + 6)
pixel_is "$png" 244 18 00FFFF    # row 1: the active header, cyan
pixel_is "$png" 564 18 FFFFFF    # row 1: the inactive header, white
pixel_is "$png" 244 30 000000    # row 2: <DIR> sub, not selected on the left
pixel_is "$png" 244 42 00FFFF    # row 3: hello.bas, selected (after Down)
pixel_is "$png" 564 30 FFFFFF    # row 2 right: its selection, white
pixel_is "$png" 564 42 000000    # row 3 right: not selected
pixel_is "$png" 636 6 000000     # row 0 past the key line: black
# some lit pixel of a colour in a cell: $1 cell x, $2 row, $3 colour
cell_has() {
    y=$(($2 * 12))
    while [ $y -lt $(($2 * 12 + 12)) ]; do
        x=$(($1 * 8))
        while [ $x -lt $(($1 * 8 + 8)) ]; do
            [ "$("$PROBE" png "$png" pixel $x $y)" = "$3" ] && return 0
            x=$((x + 1))
        done
        y=$((y + 1))
    done
    return 1
}
cell_has 39 10 00FFFF || fail "no cyan divider in cell 39 of row 10"
cell_has 0 39 FFFF00 || fail "the status line (row 39) is not yellow"
cell_has 0 0 00FFFF || fail "the key line (row 0) is not cyan"
finish
