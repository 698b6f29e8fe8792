#!/bin/sh
# highscore.sh - examples/highscore.bas keeps its table in B:/scores.txt
# across runs: seven players, one run each (name and score on stdin); the
# table keeps the best five, equal scores in the order they came.
. "$(dirname "$0")/../limits/lib.sh"
: "${EXAMPLES:?}"
run="$OUT/highscore.d"
rm -rf "$run"
mkdir -p "$run/B" "$run/A"
cp "$EXAMPLES/highscore.bas" "$run/B/"
for e in "ANN 420" "BOB 999" "CY 420" "DEE 10" "EVE 500" "FAY 5" "GUS 700"; do
    set -- $e
    printf '%s\n%s\n' "$1" "$2" | "$RAYMITE" --headless --drive "A=$run/A" --drive "B=$run/B" \
        "$run/B/highscore.bas" >"$OUT/highscore.$1.out" 2>"$OUT/highscore.$1.err"
    st=$?
    [ "$st" = 0 ] || fail "$1: exit status $st: $(cat "$OUT/highscore.$1.err")"
done
printf 'BOB, 999\r\nGUS, 700\r\nEVE, 500\r\nANN, 420\r\nCY, 420\r\n' >"$OUT/highscore.want"
cmp -s "$OUT/highscore.want" "$run/B/scores.txt" || fail "scores.txt: $(cat -A "$run/B/scores.txt")"
grep -q '^Not in the table this time$' "$OUT/highscore.FAY.out" || fail "FAY (5) got into the table"
grep -q '^You are number 3$' "$OUT/highscore.CY.out" || fail "CY (420 after ANN's 420) is not number 3"
grep -q '^You are number 2$' "$OUT/highscore.GUS.out" || fail "GUS (700) is not number 2"
[ -z "$(ls -A "$run/A")" ] || fail "A: was written"
finish
