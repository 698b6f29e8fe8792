#!/bin/sh
# colour.sh RAYMITE OUTDIR - OPTION COLOURCODE ON in a real terminal (tmux,
# 60 x 14): a program typed in lower case with AUTOSAVE, EDIT, and the
# screen captured with its attributes (capture-pane -e). Each character's
# colour is compared with classes written here by hand from the manual
# (keywords cyan, comments yellow, ...) and the firmware editor's rules
# (docs/prompt.md "Colour coding"): c cyan (SGR 36), g green (32),
# m magenta (35), y yellow (33), w white (37); "." a space, not checked.
# Then Home, F4, Right, Right: the two marked characters on blue (SGR 44),
# the third not.
set -u
r=$1
out=$2
command -v tmux >/dev/null 2>&1 || { echo "SKIP: tmux is not installed"; exit 77; }
command -v python3 >/dev/null 2>&1 || { echo "SKIP: python3 is not installed"; exit 77; }
d="$out/colour.d"
rm -rf "$d"
mkdir -p "$d"
s="raymite-colour-$$"
export TMUX_TMPDIR="$out"
tmux -f /dev/null new-session -d -s "$s" -x 60 -y 14 \
    "cd '$d' && XDG_STATE_HOME='$d/state' XDG_DATA_HOME='$d/data' XDG_CONFIG_HOME='$d/config' '$r' --headless"
trap 'tmux kill-session -t "$s" 2>/dev/null' EXIT
keys() { tmux send-keys -t "$s" "$@"; sleep 0.15; }
sleep 0.3
keys 'option colourcode on' Enter
keys 'autosave' Enter
keys -l 'x1 = &hff + 2.5'
keys Enter
keys -l "print \"a\";x1 ' note"
keys Enter
keys 'rem all' Enter
keys -l 'if a$="b" then print left$(a$, 2)'
keys Enter
keys 'option base 1' Enter
keys '/* block' Enter
keys 'still */ x = 1' Enter
keys C-z
keys 'edit' Enter
sleep 0.5
tmux capture-pane -e -p -t "$s" > "$d/edit.screen"
keys Home F4 Right Right
sleep 0.5
tmux capture-pane -e -p -t "$s" > "$d/mark.screen"
keys Escape Escape
sleep 0.2
python3 - "$d/edit.screen" "$d/mark.screen" <<'PY'
import re, sys
want = [
    ('x1 = &hff + 2.5',                 'ww.w.gggg.w.ggg'),
    ('Print "a";x1 \' note',            'ccccc.mmmwww.yyyyyy'),
    ('Rem all',                         'yyyyyyy'),
    ('If a$="b" Then Print Left$(a$, 2)', 'cc.wwwmmm.cccc.ccccc.cccccwwww.gw'),
    ('Option base 1',                   'cccccc.cccc.g'),
    ('/* block',                        'yyyyyyyy'),
    ('still */ x = 1',                  'yyyyyyyy.w.w.g'),
]
names = {30: 'k', 31: 'r', 32: 'g', 33: 'y', 34: 'b', 35: 'm', 36: 'c', 37: 'w'}

def parse(path):
    rows = []
    for line in open(path, encoding='utf-8', errors='replace').read().split('\n'):
        fg, bg, chars = 'd', 'd', []
        for tok in re.split(r'(\x1b\[[0-9;]*m)', line):
            if tok.startswith('\x1b['):
                codes = [int(x) if x else 0 for x in tok[2:-1].split(';')]
                for c in codes:
                    if c == 0: fg, bg = 'd', 'd'
                    elif c in names: fg = names[c]
                    elif c == 39: fg = 'd'
                    elif c == 44: bg = 'b'
                    elif c == 49: bg = 'd'
            else:
                chars += [(ch, fg, bg) for ch in tok]
        rows.append(chars)
    return rows

bad = 0
rows = parse(sys.argv[1])
for i, (text, cls) in enumerate(want):
    assert len(text) == len(cls), (text, cls)
    got = ''.join(ch for ch, _, _ in rows[i]).rstrip()
    if got != text:
        print('row %d text %r, expected %r' % (i, got, text)); bad = 1; continue
    for j, k in enumerate(cls):
        if k != '.' and rows[i][j][1] != k:
            print('row %d %r col %d %r: colour %s, expected %s' % (i, text, j, text[j], rows[i][j][1], k)); bad = 1
rows = parse(sys.argv[2])
for j, b in enumerate('bbd'):
    if rows[0][j][2] != b:
        print('marked row 0 col %d: background %s, expected %s' % (j, rows[0][j][2], b)); bad = 1
sys.exit(bad)
PY
