#!/bin/sh
# prog_in_drive.sh - `raymite --drive B=DIR DIR/game/main.bas` starts in the
# program's folder B:/game, as after CHDIR "game" and RUN there: its
# #INCLUDE files and data files are found beside it, MM.INFO$(PATH) names
# that folder, and ".." still cannot leave the drive.
. "$(dirname "$0")/../limits/lib.sh"
run="$OUT/prog_in_drive.d"
rm -rf "$run"
mkdir -p "$run/B/game/data" "$run/A"
printf 'level 1\n' >"$run/B/game/data/level.txt"
printf 'SUB hello\n  PRINT "included"\nEND SUB\n' >"$run/B/game/lib.inc"
cat >"$run/B/game/main.bas" <<'EOT'
#INCLUDE "lib.inc"
hello
OPEN "data/level.txt" FOR INPUT AS #1
LINE INPUT #1, a$ : CLOSE #1
PRINT a$
PRINT CWD$
PRINT MM.INFO$(PATH)
CHDIR "../../.."
PRINT CWD$
EOT
"$RAYMITE" --headless --drive "A=$run/A" --drive "B=$run/B" "$run/B/game/main.bas" \
    >"$OUT/prog_in_drive.out" 2>"$OUT/prog_in_drive.err" ||
    fail "exit status $?: $(cat "$OUT/prog_in_drive.err")"
printf 'included\nlevel 1\nB:/game\nB:/game/\nB:/\n' >"$OUT/prog_in_drive.want"
cmp -s "$OUT/prog_in_drive.want" "$OUT/prog_in_drive.out" ||
    fail "output: $(cat "$OUT/prog_in_drive.out")"
finish
