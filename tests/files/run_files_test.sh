#!/bin/sh
# run_files_test.sh RAYMITE NAME.bas OUTDIR - one file-command test on
# fresh temporary drives. Layout of a run, in OUTDIR/NAME.d:
#   A/ and B/  the drive folders (--drive A=... --drive B=...); NAME.bas is
#              copied into B/ and run from there
#   outside/   a folder beside the drives holding "canary"; after the run it
#              must hold exactly that file with its text (the sandbox)
# Files beside NAME.bas:
#   NAME.setup    shell run in OUTDIR/NAME.d before (make files, links)
#   NAME.expected exact stdout (required)
#   NAME.err      the error report: line 1 compared without case or
#                 spacing, line 2 exactly; exit status 1 implied
#   NAME.stderr   exact stderr (a report without a program line); use
#                 NAME.status for its exit status
#   NAME.tree     expected "find A B" listing after the run ("path size"
#                 for files, "path/" for folders; NAME.bas left out)
#   NAME.args     extra options
#   NAME.status   expected exit status when it is neither 0 nor 1
#   NAME.ulimit   a file-size limit (ulimit -f, 512-byte blocks) for the run
#   NAME.check    shell run in OUTDIR/NAME.d after the run; nonzero fails
#                 (the flash slots are in state/raymite/flash: XDG_STATE_HOME
#                 is OUTDIR/NAME.d/state, never the user's)
# TZ is UTC so that FILES prints the times the setup gave.
set -u
raymite=$1
bas=$2
outdir=$3
dir=$(cd "$(dirname "$bas")" && pwd)
name=$(basename "$bas" .bas)
run="$outdir/$name.d"
rm -rf "$run"
mkdir -p "$run/A" "$run/B" "$run/outside"
echo "do not touch" >"$run/outside/canary"
cp "$dir/$name.bas" "$run/B/$name.bas"
fail=0
if [ -f "$dir/$name.setup" ]; then
    (cd "$run" && TZ=UTC sh "$dir/$name.setup") || { echo "FAIL $name: setup"; exit 1; }
fi
args=""
[ -f "$dir/$name.args" ] && args=$(cat "$dir/$name.args")
want_status=0
[ -f "$dir/$name.err" ] && want_status=1
[ -f "$dir/$name.status" ] && want_status=$(cat "$dir/$name.status")
limit=unlimited
[ -f "$dir/$name.ulimit" ] && limit=$(cat "$dir/$name.ulimit")
out="$outdir/$name.out"
errout="$outdir/$name.errout"
# shellcheck disable=SC2086
(ulimit -f "$limit" && exec env TZ=UTC XDG_STATE_HOME="$run/state" "$raymite" --headless --seed 1 \
    --drive "A=$run/A" --drive "B=$run/B" $args "$run/B/$name.bas") \
    >"$out" 2>"$errout" </dev/null
status=$?
if ! diff -u "$dir/$name.expected" "$out"; then
    echo "FAIL $name: stdout differs"
    fail=1
fi
if [ "$status" != "$want_status" ]; then
    echo "FAIL $name: exit status $status, expected $want_status"
    cat "$errout"
    fail=1
fi
norm() { tr 'A-Z' 'a-z' | tr -d ' \t'; }
if [ -f "$dir/$name.err" ]; then
    exp1=$(sed -n 1p "$dir/$name.err" | norm)
    got1=$(sed -n 1p "$errout" | norm)
    exp2=$(sed -n 2p "$dir/$name.err")
    got2=$(sed -n 2p "$errout")
    if [ "$exp1" != "$got1" ] || [ "$exp2" != "$got2" ]; then
        echo "FAIL $name: error report differs"
        echo "--- expected"; cat "$dir/$name.err"
        echo "+++ actual"; cat "$errout"
        fail=1
    fi
elif [ -f "$dir/$name.stderr" ]; then
    if ! diff -u "$dir/$name.stderr" "$errout"; then
        echo "FAIL $name: stderr differs"
        fail=1
    fi
elif [ -s "$errout" ]; then
    echo "FAIL $name: unexpected stderr"
    cat "$errout"
    fail=1
fi
if [ -f "$dir/$name.check" ]; then
    (cd "$run" && sh "$dir/$name.check") || { echo "FAIL $name: check"; fail=1; }
fi
# the sandbox: outside holds the canary and nothing else
if [ "$(cd "$run/outside" && ls -A)" != "canary" ] ||
   [ "$(cat "$run/outside/canary")" != "do not touch" ]; then
    echo "FAIL $name: the folder outside the drives was changed"
    ls -la "$run/outside"
    fail=1
fi
if [ -f "$dir/$name.tree" ]; then
    (cd "$run" && find A B -mindepth 1 ! -path "B/$name.bas" | sort | while read -r p; do
        if [ -L "$p" ]; then echo "$p ->"
        elif [ -d "$p" ]; then echo "$p/"
        else echo "$p $(wc -c <"$p" | tr -d ' ')"; fi
    done) >"$outdir/$name.gottree"
    if ! diff -u "$dir/$name.tree" "$outdir/$name.gottree"; then
        echo "FAIL $name: drive contents differ"
        fail=1
    fi
fi
exit $fail
