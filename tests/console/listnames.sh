#!/bin/sh
# listnames.sh RAYMITE OUTDIR - LIST COMMANDS and LIST FUNCTIONS at the
# prompt, checked against the firmware's layout (Commands.c): the names
# sorted without regard to case, five to a line, each but a line's last
# padded to 15 columns, then "Total of N commands" / "Total of N functions
# and operators"; the names are every command (function) raymite accepts
# (--list-names, and the prompt's own commands), each once, spelt as the
# firmware's tables spell them (a few written here by hand); with OPTION
# CASE UPPER in capitals.
set -u
r=$1
out=$2
d="$out/listnames.d"
rm -rf "$d"
mkdir -p "$d"
cd "$d" || exit 1
export XDG_STATE_HOME="$d/state" XDG_CONFIG_HOME="$d/config" XDG_DATA_HOME="$d/data"
"$r" --list-names > names.txt || exit 1
printf 'list commands\nlist functions\noption case upper\nlist commands\nlist commands x\n' |
    "$r" --headless > session.out 2> session.err || { echo "FAIL: exit status"; exit 1; }
python3 - names.txt session.out <<'PY'
import sys
names = [l.split(" ", 1) for l in open(sys.argv[1]).read().splitlines()]
cmds = {n.upper() for k, n in names if k in "ck"}
# the prompt's own commands (src/console)
cmds |= {"RUN", "NEW", "LIST", "LOAD", "SAVE", "AUTOSAVE", "EDIT", "FM", "CALC", "VAR", "HELP"}
funs = {n.upper() for k, n in names if k == "f"}
funs |= {"^", "*", "/", "\\", "MOD", "+", "-", "<<", ">>", "<>", "<", ">", "<=",
         "=<", ">=", "=>", "=", "AND", "OR", "XOR", "NOT", "INV"}
out = open(sys.argv[2]).read().split("\n")
bad = []

def block(start, total_word):
    i = out.index(start) + 1
    got = []
    while not out[i].startswith("Total of "):
        line = out[i]
        fields = [line[k:k + 15] for k in range(0, 60, 15)]
        fields.append(line[60:])
        for k, f in enumerate(fields):
            if k < 4 and f and len(f) == 15 and f.rstrip() != f[:len(f.rstrip())]:
                bad.append("bad padding: %r" % line)
        cells = [f.rstrip() for f in fields if f.strip()]
        if len(cells) != 5 and not out[i + 1].startswith("Total of "):
            bad.append("a line that is not the last has %d names: %r" % (len(cells), line))
        got += cells
        i += 1
    want_total = "Total of %d %s" % (len(got), total_word)
    if out[i] != want_total:
        bad.append("%r, expected %r" % (out[i], want_total))
    if got != sorted(got, key=str.lower):
        bad.append("not sorted without regard to case")
    return got, i + 1

c1, nxt = block("> list commands", "commands")
if {x.upper() for x in c1} != cmds or len(c1) != len(cmds):
    bad.append("commands differ: extra %s, missing %s" % (
        sorted({x.upper() for x in c1} - cmds), sorted(cmds - {x.upper() for x in c1})))
for w in ["Print", "End Sub", "Exit For", "Case Else", "Line Input", "FRAMEBUFFER",
          "CLS", "MODE", "Autosave", "GoSub", "SetTick", "Ray", "VAR"]:
    if w not in c1:
        bad.append("LIST COMMANDS has no %r" % w)
f1, nxt = block("> list functions", "functions and operators")
if {x.upper() for x in f1} != funs:
    bad.append("functions differ: extra %s, missing %s" % (
        sorted({x.upper() for x in f1} - funs), sorted(funs - {x.upper() for x in f1})))
for w in ["Abs(", "Left$(", "MID$(", "Inkey$", "MM.Info(", "Mod", "<>", "=<", "And", "Pi", "RGB("]:
    if w not in f1:
        bad.append("LIST FUNCTIONS has no %r" % w)
i = [k for k, l in enumerate(out) if l == "> list commands"][1]
# the second LIST COMMANDS (OPTION CASE UPPER): the same names in capitals
rest = out[i + 1:]
up = []
for line in rest:
    if line.startswith("Total of "):
        break
    up += [line[k:k + 15].rstrip() for k in range(0, 60, 15) if line[k:k + 15].strip()]
    if line[60:].strip():
        up.append(line[60:].rstrip())
if up != [x.upper() for x in c1]:
    bad.append("with OPTION CASE UPPER: %s" % up[:10])
if "> list commands x" not in out or out[out.index("> list commands x") + 1] != "Error : Syntax":
    bad.append("LIST COMMANDS x did not give Error : Syntax")
for b in bad:
    print("FAIL:", b)
sys.exit(1 if bad else 0)
PY
