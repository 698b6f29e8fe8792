#!/bin/sh
# run_bas_test.sh RAYMITE NAME.bas OUTDIR - run one BASIC test program.
# Expected results beside NAME.bas:
#   NAME.expected  exact stdout (required)
#   NAME.err       stderr of an error case: line 1 "[N] source line" compared
#                  without regard to case or spacing, line 2 "Error : msg"
#                  exactly; exit status 1 is implied
#   NAME.status    expected exit status, when it is neither 0 nor 1
#   NAME.stderr    exact stderr for non-BASIC failures (timeouts, ...)
#   NAME.args      extra raymite options (default: --seed 1)
#   NAME.keys      one --keys SCRIPT argument (text items may hold blanks)
#   NAME.stdin     standard input (default: /dev/null)
# The actual output is written to OUTDIR/NAME.out (and .errout); a
# mismatch prints a unified diff and fails.
set -u
raymite=$1
bas=$2
outdir=$3
dir=$(dirname "$bas")
name=$(basename "$bas" .bas)
mkdir -p "$outdir"
out="$outdir/$name.out"
errout="$outdir/$name.errout"
args="--seed 1"
[ -f "$dir/$name.args" ] && args=$(cat "$dir/$name.args")
want_status=0
[ -f "$dir/$name.err" ] && want_status=1
[ -f "$dir/$name.status" ] && want_status=$(cat "$dir/$name.status")
# Always headless: a display must not turn a test into a window run on real
# time.
stdin=/dev/null
[ -f "$dir/$name.stdin" ] && stdin="$dir/$name.stdin"
# The flash slots and the LIBRARY live in XDG_STATE_HOME: never the user's,
# whose library would run before every test program.
XDG_STATE_HOME="$outdir/state"
export XDG_STATE_HOME
if [ -f "$dir/$name.keys" ]; then
    # shellcheck disable=SC2086
    "$raymite" --headless $args --keys "$(cat "$dir/$name.keys")" "$bas" \
        >"$out" 2>"$errout" <"$stdin"
else
    # shellcheck disable=SC2086
    "$raymite" --headless $args "$bas" >"$out" 2>"$errout" <"$stdin"
fi
status=$?
fail=0
if ! diff -u "$dir/$name.expected" "$out" >"$outdir/$name.diff"; then
    echo "FAIL $name: stdout differs"
    cat "$outdir/$name.diff"
    fail=1
fi
if [ "$status" != "$want_status" ]; then
    echo "FAIL $name: exit status $status, expected $want_status"
    fail=1
fi
norm() { tr 'A-Z' 'a-z' | tr -d ' \t'; }
if [ -f "$dir/$name.err" ]; then
    exp1=$(sed -n 1p "$dir/$name.err" | norm)
    got1=$(sed -n 1p "$errout" | norm)
    exp2=$(sed -n 2p "$dir/$name.err")
    got2=$(sed -n 2p "$errout")
    lines=$(wc -l <"$errout")
    if [ "$exp1" != "$got1" ] || [ "$exp2" != "$got2" ] || [ "$lines" -ne 2 ]; then
        echo "FAIL $name: error report differs"
        echo "--- expected"
        cat "$dir/$name.err"
        echo "+++ actual"
        cat "$errout"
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
exit $fail
