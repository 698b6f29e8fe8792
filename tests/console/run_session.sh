#!/bin/sh
# run_session.sh RAYMITE NAME.in OUTDIR - one prompt session: NAME.in piped
# into `raymite --headless` (no program: the prompt) in an empty folder of
# its own, with the state and the A: drive inside it (A: is current at the
# prompt: LOAD / SAVE files land in NAME.d/data/raymite/A), stdout compared
# with NAME.expected, written by hand from the manual and the firmware's
# texts. NAME.setup/ (optional) is copied onto A: first; NAME.files
# (optional) lists names whose contents on A: afterwards must equal
# tests/console/NAME.name.
set -u
raymite=$1
in=$2
outdir=$3
dir=$(dirname "$in")
name=$(basename "$in" .in)
work="$outdir/$name.d"
rm -rf "$work"
mkdir -p "$work"
drive_a="$work/data/raymite/A"
mkdir -p "$drive_a"
[ -d "$dir/$name.setup" ] && cp "$dir/$name.setup"/* "$drive_a"/
out="$outdir/$name.out"
(cd "$work" && XDG_STATE_HOME="$work/state" XDG_DATA_HOME="$work/data" XDG_CONFIG_HOME="$work/config" "$raymite" --headless --seed 1 --timeout 20 <"$in" >"$out" 2>"$outdir/$name.errout")
status=$?
fail=0
if ! diff -u "$dir/$name.expected" "$out" >"$outdir/$name.diff"; then
    echo "FAIL $name: stdout differs"
    cat "$outdir/$name.diff"
    fail=1
fi
if [ "$status" != 0 ]; then
    echo "FAIL $name: exit status $status, expected 0"
    cat "$outdir/$name.errout"
    fail=1
fi
if [ -s "$outdir/$name.errout" ]; then
    echo "FAIL $name: stderr not empty"
    cat "$outdir/$name.errout"
    fail=1
fi
if [ -f "$dir/$name.files" ]; then
    while read -r f; do
        cmp -s "$dir/$name.$f" "$drive_a/$f" || { echo "FAIL $name: file $f differs"; fail=1; }
    done <"$dir/$name.files"
fi
exit $fail
