#!/bin/sh
# noecho.sh RAYMITE OUTDIR - AUTOSAVE NOECHO: what comes is not echoed
# until the input pauses for 100 ms; then the firmware says how to end
# ("Enter ctrl-Z, F1, or F2 to exit") and echoes from then on. The
# expected transcript is written by hand from the firmware's cmd_autosave.
set -u
r=$1
out=$2/noecho.d
rm -rf "$out"
mkdir -p "$out"
cd "$out" || exit 1
export XDG_STATE_HOME="$out/state" XDG_DATA_HOME="$out/data" XDG_CONFIG_HOME="$out/config"
{ printf 'autosave noecho\nprint 1\n'; sleep 0.6; printf 'print 2\n\032list\n'; } |
    "$r" --headless --timeout 20 >got 2>err
cat >want <<'X'
PicoMiteVGA MMBasic RP2350A Edition V6.03.00
Copyright 2011-2026 Geoff Graham
Copyright 2016-2026 Peter Mather

> autosave noecho
Enter ctrl-Z, F1, or F2 to exit
print 2
> list
Print 1
Print 2
> 
X
fail=0
diff -u want got || { echo "FAIL noecho: stdout differs"; fail=1; }
[ -s err ] && { echo "FAIL noecho: stderr"; cat err; fail=1; }
exit $fail
