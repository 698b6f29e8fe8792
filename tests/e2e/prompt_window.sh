#!/bin/sh
# The prompt in the real SDL window under Xvfb: raymite --window with no
# program, keys typed through the X server (xdotool): "print 2+2" Return,
# then "prnt 3", four Lefts, "i" (the line becomes "print 3"), Return; F12
# saves a screenshot; Ctrl-D on the empty line ends raymite (status 0). The
# screenshot is read by a small PNG decoder here and checked against the
# text layout counted by hand: 8 x 12 cells, the banner's three lines and
# an empty one, then "> print 2+2" (11 cells) on text row 4, " 4" (cell 1)
# on row 5, "> print 3" (9 cells) on row 6, " 3" on row 7, "> " on row 8:
# lit pixels only inside those cells. Skips (77) without xvfb-run/xdotool.
. "$(dirname "$0")/lib.sh"
if [ "${1:-}" != inner ]; then
    for tool in xvfb-run xdotool; do
        command -v $tool > /dev/null 2>&1 || { echo "SKIP: $tool is not installed"; exit 77; }
    done
    exec xvfb-run -a -s "-noreset -screen 0 1280x1024x24" sh "$0" inner
fi
dir="$OUT/prompt_window"
rm -rf "$dir"
mkdir -p "$dir"
cd "$dir" || exit 1
export XDG_STATE_HOME="$dir/state" XDG_CONFIG_HOME="$dir/config" XDG_DATA_HOME="$dir/data"
"$RAYMITE" --window < /dev/null > run.out 2> run.err &
pid=$!
wid=$(timeout 20 xdotool search --sync --name '^raymite$' | head -1)
[ -n "$wid" ] || { fail "no raymite window appeared"; kill "$pid"; finish; }
xdotool windowfocus --sync "$wid"
sleep 0.5
xdotool type --delay 60 'print 2+2'
xdotool key Return
sleep 0.3
xdotool type --delay 60 'prnt 3'
xdotool key --delay 60 Left Left Left Left
xdotool type --delay 60 'i'
xdotool key Return
sleep 0.3
xdotool key F12
sleep 0.5
( sleep 20; kill "$pid" 2> /dev/null ) > /dev/null 2>&1 &
watchdog=$!
xdotool key ctrl+d
wait "$pid"
expect "exit status" 0 "$?"
kill "$watchdog" 2> /dev/null
grep -qx '> print 2+2' run.out || fail "stdout has no '> print 2+2': $(cat run.out)"
grep -qx ' 4' run.out || fail "stdout has no ' 4'"
grep -qx '> print 3' run.out || fail "stdout has no '> print 3' (the edited line)"
grep -qx ' 3' run.out || fail "stdout has no ' 3' (the edited line did not run)"
[ -f raymite-0001.png ] || { fail "no screenshot"; finish; }
python3 - raymite-0001.png <<'PY' || fail "screen layout"
import sys, zlib, struct
data = open(sys.argv[1], "rb").read()
assert data[:8] == b"\x89PNG\r\n\x1a\n"
pos, idat, w, pal = 8, b"", 0, None
while pos < len(data):
    n, kind = struct.unpack(">I4s", data[pos:pos + 8])
    body = data[pos + 8:pos + 8 + n]
    if kind == b"IHDR":
        w, h, depth, ctype = struct.unpack(">IIBB", body[:10])
        assert depth == 8 and ctype in (2, 3, 6), (depth, ctype)
        bpp = {2: 3, 3: 1, 6: 4}[ctype]
    elif kind == b"PLTE":
        pal = [body[i:i + 3] for i in range(0, len(body), 3)]
    elif kind == b"IDAT":
        idat += body
    pos += 12 + n
raw = zlib.decompress(idat)
stride = w * bpp
rows, prev = [], bytearray(stride)
for y in range(h):
    f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
    for i in range(stride):
        a = line[i - bpp] if i >= bpp else 0
        b, c = prev[i], prev[i - bpp] if i >= bpp else 0
        if f == 1: line[i] = (line[i] + a) & 255
        elif f == 2: line[i] = (line[i] + b) & 255
        elif f == 3: line[i] = (line[i] + (a + b) // 2) & 255
        elif f == 4:
            p = a + b - c
            pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
            line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
    rows.append(line)
    prev = line
def lit_cells(row):  # the 8-pixel cells of text row `row` with any lit pixel
    cells = set()
    for y in range(row * 12, row * 12 + 12):
        for x in range(w):
            px = pal[rows[y][x]] if bpp == 1 else rows[y][x * bpp:x * bpp + 3]
            if any(px):
                cells.add(x // 8)
    return cells
want = {4: set(range(0, 11)) - {1, 7}, 5: {1}, 6: set(range(0, 9)) - {1, 7}, 7: {1}, 8: {0}}
bad = 0
for row, cells in want.items():
    got = lit_cells(row)
    if got != cells:
        print("text row %d: lit cells %s, expected %s" % (row, sorted(got), sorted(cells)))
        bad = 1
if lit_cells(3) or lit_cells(9):
    print("text rows 3 / 9 not empty")
    bad = 1
sys.exit(bad)
PY
finish
