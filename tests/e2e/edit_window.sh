#!/bin/sh
# EDIT on the window's screen under Xvfb, with real key presses (xdotool):
# OPTION COLOURCODE ON; a program typed in lower case with AUTOSAVE (ended
# by Ctrl-Z) fails at line 3; EDIT opens there; End, Backspace, "2" fix it;
# F12 saves a screenshot of the editor; Up Up Home, F4 and three Rights
# mark "x ="; a second screenshot; ESC leaves mark mode, F1 saves; RUN
# prints the fixed result, LIST the fixed line; Ctrl-D ends raymite.
# The screenshots are checked cell by cell (MODE 1, font 1: 80 x 40 cells
# of 8 x 12) against the layout and colours the manual and the firmware's
# editor give, written here by hand: the program as LIST shows it (Title
# case), keywords cyan, numbers green, strings magenta, comments yellow,
# the rest white on black; the rule a magenta line 6 pixels above the
# status row; the status row the widest legend that fits beside
# "L:3 C:8 INS" at the right; the cursor a line under its cell; marked
# text on blue. Skips (77) without xvfb-run/xdotool.
. "$(dirname "$0")/lib.sh"
if [ "${1:-}" != inner ]; then
    for tool in xvfb-run xdotool python3; do
        command -v $tool > /dev/null 2>&1 || { echo "SKIP: $tool is not installed"; exit 77; }
    done
    exec xvfb-run -a -s "-noreset -screen 0 1280x1024x24" sh "$0" inner
fi
dir="$OUT/edit_window"
rm -rf "$dir"
mkdir -p "$dir"
cd "$dir" || exit 1
export XDG_STATE_HOME="$dir/state" XDG_CONFIG_HOME="$dir/config" XDG_DATA_HOME="$dir/data"
"$RAYMITE" --window < /dev/null > run.out 2> run.err &
pid=$!
wid=$(timeout 20 xdotool search --sync --name '^raymite$' | head -1)
[ -n "$wid" ] || { fail "no raymite window appeared"; kill "$pid"; finish; }
( sleep 60; kill "$pid" 2> /dev/null ) > /dev/null 2>&1 &
watchdog=$!
xdotool windowfocus --sync "$wid"
sleep 0.5
line() { xdotool type --delay 40 "$1"; xdotool key Return; sleep 0.2; }
line 'option colourcode on'
line 'autosave'
line 'x = 5'
line "print \"x is\"; x ' the value"
line 'y = 1/0'
xdotool key ctrl+z
sleep 0.3
line 'run'
line 'edit'
sleep 0.3
xdotool key --delay 80 End BackSpace
xdotool type --delay 80 '2'
sleep 1
xdotool key F12
sleep 0.5
xdotool key --delay 80 Up Up Home F4 Right Right Right
sleep 1
xdotool key F12
sleep 0.5
xdotool key --delay 80 Escape F1
sleep 0.3
line 'run'
line 'list'
xdotool key ctrl+d
wait "$pid"
expect "exit status" 0 "$?"
kill "$watchdog" 2> /dev/null
grep -qx '\[3\] y = 1/0' run.out || fail "the first run did not fail at line 3: $(cat run.out)"
n=$(grep -cx 'x is 5' run.out)
expect "runs that printed 'x is 5'" 2 "$n"
expect "Divide by zero errors" 1 "$(grep -c 'Divide by zero' run.out)"
grep -qx 'y = 1/2' run.out || fail "LIST does not show the fixed line"
for f in raymite-0001.png raymite-0002.png; do
    [ -f $f ] || { fail "no screenshot $f"; finish; }
done
python3 - "$E2E" <<'PY' || fail "the editor's screen"
import sys
sys.path.insert(0, sys.argv[1])
import png_read

W, C, G, M, Y, BLACK, BLUE = ((255, 255, 255), (0, 255, 255), (0, 255, 0),
                              (255, 0, 255), (255, 255, 0), (0, 0, 0), (0, 0, 255))
colour = {"w": W, "c": C, "g": G, "m": M, "y": Y}
# the text rows as LIST shows the program, and each cell's colour (by hand)
text = ['x = 5', 'Print "x is"; x \' the value', 'y = 1/2']
cls = ['w w g', 'ccccc mmmmmmwww yyyyyyyyyyy', 'w w gwg']
status = "L:3 C:8 INS"
legends = ["ESC:Exit F1:Save F2:Run F3/6:Find/r F4:Mrk F5:Paste F7/8:Rpl/r F9:In F10:Out F12/^A:Beautify",
           "F1:Save F2:Run F3:Find F4:Mark F5:Paste F7:Repl F7/8:Rpl/r F12/^A:Btfy",
           "F1:Save F2:Run F3:Find F4:Mrk F5:Pst F9:In F10:Out ^A:Btfy"]
legend = [l for l in legends if len(l) <= 80 - len(status) - 1][0]
bad = []

def cell(px, col, row):
    return [px(col * 8 + x, row * 12 + y) for y in range(12) for x in range(8)]

def check(name, mark):
    w, h, px = png_read.read(name)
    assert (w, h) == (640, 480), (w, h)
    for row in range(40):
        want = {}
        if row < 3:
            for i, ch in enumerate(text[row]):
                want[i] = (ch, colour.get(cls[row][i]))
        elif row == 39:
            stat = status if not mark else "L:1 C:4 INS"
            s = legend if not mark else "MARK MODE  ESC=Exit DEL:Delete F4:Cut F5:Copy F10:Export"
            for i, ch in enumerate(s):
                want[i] = (ch, W)
            if stat:
                for i, ch in enumerate(stat):
                    want[80 - len(stat) + i] = (ch, W)
        for col in range(80):
            pix = cell(px, col, row)
            ch, fc = want.get(col, (" ", None))
            bg = BLUE if mark and row == 0 and col < 3 else BLACK
            if row == 38:
                # the rule: only the line 6 pixels above the status row, magenta
                for y in range(12):
                    ys = set(px(col * 8 + x, row * 12 + y) for x in range(8))
                    exp = {M} if y == 6 else {BLACK}
                    if ys != exp:
                        bad.append("%s rule cell %d row-pixel %d: %s" % (name, col, y, ys))
                continue
            cur = (row, col) == ((0, 3) if mark else (2, 7))
            if cur:  # the cursor: the cell's bottom pixel row lit, nothing else
                if set(pix[88:]) != {W} or set(pix[:88]) != {BLACK}:
                    bad.append("%s cursor cell: %s" % (name, sorted(set(pix))))
                continue
            lit = set(p for p in pix if p != bg)
            if ch == " ":
                if lit or set(pix) != {bg}:
                    bad.append("%s cell (%d,%d) should be blank on %s: %s" % (name, col, row, bg, sorted(set(pix))))
            elif lit != {fc} or bg not in set(pix):
                bad.append("%s cell (%d,%d) '%s': colours %s, expected %s on %s" % (name, col, row, ch, sorted(set(pix)), fc, bg))

check("raymite-0001.png", False)
check("raymite-0002.png", True)
for b in bad[:20]:
    print(b)
sys.exit(1 if bad else 0)
PY
finish
