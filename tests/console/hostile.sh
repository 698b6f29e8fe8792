#!/bin/sh
# hostile.sh RAYMITE OUTDIR - bad input at the prompt: a paste of 10,000
# lines through AUTOSAVE (kept whole: SAVE writes exactly those lines back;
# RUN counts them), binary bytes and an unfinished escape sequence in the
# typed lines, a line of 100,000 characters, AUTOSAVE cut off by the end of
# input (what came is kept), and the end of input itself (status 0, the
# program kept for the next start). Expected values come from the
# generated input, not from raymite.
set -u
r=$1
out=$2/hostile.d
rm -rf "$out"
mkdir -p "$out"
cd "$out" || exit 1
export XDG_STATE_HOME="$out/state" XDG_DATA_HOME="$out/data" XDG_CONFIG_HOME="$out/config"
fail=0
# 10,000 lines already in LIST's spelling, so SAVE must write them unchanged
python3 - <<'PY'
with open("paste.bas", "w") as f:
    f.write("n = 0\n")
    for i in range(1, 9999):
        f.write("n = n + %d\n" % (i % 7))
    f.write('Print "sum"; n\n')
PY
want_sum=$(python3 -c 'print(sum(i % 7 for i in range(1, 9999)))')
{ printf 'autosave\n'; cat paste.bas; printf '\032save "back"\nrun\n'; } |
    "$r" --headless --timeout 60 >paste.out 2>paste.err
st=$?
[ "$st" = 0 ] || { echo "FAIL paste: status $st"; fail=1; }
cmp -s paste.bas "$XDG_DATA_HOME/raymite/A/back.bas" || { echo "FAIL paste: SAVE did not write the 10,000 lines back"; fail=1; }
grep -qx "sum $want_sum" paste.out || { echo "FAIL paste: RUN did not print sum $want_sum"; tail -3 paste.out; fail=1; }
[ -s paste.err ] && { echo "FAIL paste: stderr"; cat paste.err; fail=1; }
# binary bytes, an escape sequence cut short, a 100,000-character line
python3 - <<'PY'
import sys
with open("bin.in", "wb") as f:
    f.write(b'PRINT "a\x00\x01\xff\x1b[b"; 1\n')
    f.write(b'\x1b[\n')
    f.write(b'PRINT ' + b'9' * 100000 + b'\n')
    f.write(bytes(range(256)) + b'\n')
    f.write(b'PRINT "alive"\n')
PY
"$r" --headless --timeout 20 <bin.in >bin.out 2>bin.err
st=$?
[ "$st" = 0 ] || { echo "FAIL binary: status $st"; fail=1; }
grep -qx 'a\[b 1' bin.out || { echo "FAIL binary: control bytes not dropped"; fail=1; }
grep -qx 'Error : Line is too long' bin.out || { echo "FAIL binary: long line not refused"; fail=1; }
grep -qx 'alive' bin.out || { echo "FAIL binary: the prompt did not go on"; fail=1; }
# AUTOSAVE cut off by the end of input: the lines that came are kept, and
# the next start has them (the program survives a restart)
printf 'autosave\nprint "kept"\n' | "$r" --headless >cut.out 2>&1
printf 'list\nrun\n' | "$r" --headless >cut2.out 2>&1
grep -qx 'Print "kept"' cut2.out || { echo "FAIL restart: program not kept"; cat cut2.out; fail=1; }
grep -qx 'kept' cut2.out || { echo "FAIL restart: program does not run"; fail=1; }
[ -f "$XDG_STATE_HOME/raymite/program.bas" ] || { echo "FAIL restart: no state file"; fail=1; }
# NEW is kept too
printf 'new\n' | "$r" --headless >/dev/null 2>&1
[ -s "$XDG_STATE_HOME/raymite/program.bas" ] && { echo "FAIL restart: NEW not kept"; fail=1; }
# raymite --prompt PROG.bas args: the program runs first (MM.CMDLINE$ from
# the arguments), fails, and the prompt stays with its variables
printf 'x = 7\nprint "args "; mm.cmdline$\ny = 1/0\n' >first.bas
printf 'print x\n' | "$r" --headless --prompt first.bas a b >first.out 2>&1
st=$?
[ "$st" = 0 ] || { echo "FAIL --prompt PROG: status $st"; fail=1; }
printf '%s\n' 'args a b' '[3] y = 1/0' 'Error : Divide by zero' '> print x' ' 7' '> ' >first.want
tail -6 first.out | cmp -s - first.want || { echo "FAIL --prompt PROG: output"; diff first.want first.out; fail=1; }
# saved options survive a restart: OPTION CASE LOWER, then LIST in a new
# process; OPTION AUTORUN ON runs the program at the start, without the
# banner
printf 'autosave\nprint "auto"\n\032option case lower\noption autorun on\n' |
    "$r" --headless >opt1.out 2>&1
printf 'list\n' | "$r" --headless >opt2.out 2>&1
grep -qx 'print "auto"' opt2.out || { echo "FAIL options: CASE LOWER not kept"; cat opt2.out; fail=1; }
[ "$(head -1 opt2.out)" = "auto" ] || { echo "FAIL options: AUTORUN did not run first"; cat opt2.out; fail=1; }
grep -q 'PicoMiteVGA' opt2.out && { echo "FAIL options: banner with AUTORUN"; fail=1; }
exit $fail
