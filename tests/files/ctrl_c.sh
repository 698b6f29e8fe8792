#!/bin/sh
# ctrl_c.sh - a program that has written to files on both drives and is
# then stopped by Ctrl-C (SIGINT) or by --timeout: everything it wrote is on
# disk (program end flushes and closes every open file), exit 130 / 124.
# Uses tests/limits/lib.sh (RAYMITE from CTest, OUT a scratch folder).
. "$(dirname "$0")/../limits/lib.sh"
run="$OUT/ctrl_c.d"
rm -rf "$run"
mkdir -p "$run/A" "$run/B"
cat >"$run/B/w.bas" <<'BAS'
OPEN "log.txt" FOR OUTPUT AS #1
OPEN "A:/score.txt" FOR APPEND AS #2
PRINT #1, "written"
PRINT #2, 12345
PRINT "ready"
DO : PAUSE 10 : LOOP
BAS
check_files() {
    [ "$(cat "$run/B/log.txt")" = "$(printf 'written\r')" ] || fail "$1: B:/log.txt holds '$(cat "$run/B/log.txt")'"
    [ "$(cat "$run/A/score.txt")" = "$(printf ' 12345\r')" ] || fail "$1: A:/score.txt holds '$(cat "$run/A/score.txt")'"
}
if start sigint --headless --drive "A=$run/A" --drive "B=$run/B" "$run/B/w.bas"; then
    kill -INT "$pid"
    finish_within sigint 3000 130
    check_files sigint
fi
rm -f "$run/B/log.txt" "$run/A/score.txt"
"$RAYMITE" --headless --timeout 1 --drive "A=$run/A" --drive "B=$run/B" "$run/B/w.bas" \
    >"$OUT/timeout.out" 2>"$OUT/timeout.err" </dev/null
st=$?
[ "$st" = 124 ] || fail "timeout: exit status $st, expected 124"
check_files timeout
finish
