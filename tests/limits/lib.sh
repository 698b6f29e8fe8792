# lib.sh - shared by the tests/limits scripts: RAYMITE (the executable,
# from CTest's environment), OUT (a scratch folder), a failure counter,
# wall-clock timing, and starting a program in the background and waiting
# until it has printed "ready" (so that a signal cannot arrive before the
# program's handler is installed).
set -u
: "${RAYMITE:?}" "${OUT:?}"
mkdir -p "$OUT"
failures=0

fail() {
    echo "FAIL: $*"
    failures=$((failures + 1))
}

# now_ms: wall-clock milliseconds
now_ms() {
    echo $(($(date +%s%N) / 1000000))
}

# start NAME ARGS... : runs "$RAYMITE ARGS" in the background with stdout
# in $OUT/NAME.out and stderr in $OUT/NAME.err; sets $pid. Waits (up to
# 20 s) for a line "ready" on stdout. The old NAME.out goes first: the
# child truncates it only once it runs, and under load the wait below
# could see the last run's "ready" and signal a program whose handler is
# not installed yet (a background job starts with SIGINT ignored, so the
# signal was lost and the run hung, about 1 in 10 under load).
start() {
    name=$1
    shift
    rm -f "$OUT/$name.out"
    "$RAYMITE" "$@" >"$OUT/$name.out" 2>"$OUT/$name.err" </dev/null &
    pid=$!
    i=0
    while ! grep -q '^ready$' "$OUT/$name.out" 2>/dev/null; do
        i=$((i + 1))
        if [ "$i" -gt 400 ] || ! kill -0 "$pid" 2>/dev/null; then
            fail "$name: the program did not get ready"
            cat "$OUT/$name.err"
            kill -KILL "$pid" 2>/dev/null
            wait "$pid" 2>/dev/null
            return 1
        fi
        sleep 0.05
    done
    return 0
}

# finish_within NAME MS WANT_STATUS: waits for $pid; fails unless it ended
# with WANT_STATUS within MS milliseconds of the call (a process still
# running then is killed and counted as a failure).
finish_within() {
    name=$1 limit=$2 want=$3
    t0=$(now_ms)
    while kill -0 "$pid" 2>/dev/null; do
        if [ $(($(now_ms) - t0)) -gt "$limit" ]; then
            kill -KILL "$pid" 2>/dev/null
            wait "$pid" 2>/dev/null
            fail "$name: still running ${limit} ms later (killed)"
            return
        fi
        sleep 0.02
    done
    wait "$pid"
    st=$?
    took=$(($(now_ms) - t0))
    [ "$st" = "$want" ] || fail "$name: exit status $st, expected $want"
    echo "$name: exit status $st after $took ms"
}

finish() {
    if [ "$failures" -ne 0 ]; then
        echo "$failures check(s) failed"
        exit 1
    fi
    exit 0
}
