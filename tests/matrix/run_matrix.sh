#!/bin/sh
# run_matrix.sh RAYMITE TABLE.tab OUTDIR - the bad-input matrix for one
# table: gen.awk writes one program per row, each runs headless in a fresh
# empty current directory, and check.awk asserts every row's outcome:
#   error rows: exit status 1; stderr exactly "[N] statement" (N the line of
#     the untrapped copy) and "Error : MESSAGE"; MM.ERRMSG$ of the trapped
#     copy is MESSAGE; the state dump before the call equals the one after.
#   ok rows: exit status 0, empty stderr, each check prints its value.
# Afterwards the current directory must still be empty and the program
# folder must hold only what the generator wrote (raymite writes nothing it
# was not asked to). run_matrix.sh --summary OUTDIR... prints the coverage
# table of tables already generated.
# The loop below starts one raymite per row and nothing else: the checks
# run afterwards in a single awk process, because under the sanitizers a
# dozen small tools forked per row cost as much as the rows themselves.
set -u
here=$(cd "$(dirname "$0")" && pwd)

if [ "${1:-}" = "--summary" ]; then
    shift
    exec sh "$here/summary.sh" "$@"
fi

abs() { case $1 in /*) echo "$1" ;; *) echo "$(pwd)/$1" ;; esac; }
raymite=$(abs "$1")
tab=$(abs "$2")
outdir=$(abs "$3")
name=$(basename "$tab" .tab)
gen="$outdir/$name"
rm -rf "$gen"
mkdir -p "$gen"
if ! awk -v classes="$here/classes.txt" -v lib="$here/lib.bas" -v out="$gen" \
        -v table="$name.tab" -v dir="$(dirname "$tab")" -f "$here/gen.awk" "$tab"; then
    echo "FAIL $name: the table does not parse"
    exit 1
fi
# fixtures SPRITE LOAD reads beside the programs
for f in "$here"/*.spr; do
    [ -f "$f" ] && cp "$f" "$gen/"
done
mkdir "$gen/mdir.spr" # a folder where SPRITE LOAD wants a file
ls "$gen" | sort >"$outdir/$name.files-before"

cwd=$(mktemp -d "${TMPDIR:-/tmp}/raymite-matrix-cwd.XXXXXX")
trap 'rm -rf "$cwd"' EXIT INT TERM
start=$(date +%s)
cd "$cwd" || exit 1
while IFS='|' read -r id rest; do
    "$raymite" --headless --seed 1 --timeout 60 "$gen/$id.bas" \
        >"$gen/$id.out" 2>"$gen/$id.err" </dev/null
    echo "$id $?"
done <"$gen/rows" >"$gen/status"
cd "$outdir" || exit 1
ran=$(($(date +%s) - start))

rm -f "$gen/failed"
awk -v gen="$gen" -f "$here/check.awk" "$gen/rows"
fails=$(cat "$gen/failed" 2>/dev/null)
[ -n "$fails" ] || { echo "FAIL $name: the checker failed"; fails=1; }

# nothing written into the current directory or beside the programs
if [ -n "$(ls -A "$cwd")" ]; then
    fails=$((fails + 1))
    echo "FAIL $name: files appeared in the current directory: $(ls -A "$cwd")"
fi
ls "$gen" | grep -v -E '^[0-9]+\.(out|err|before|after|values|expect)$|^(status|failed)$' | sort \
    >"$outdir/$name.files-after"
if ! cmp -s "$outdir/$name.files-before" "$outdir/$name.files-after"; then
    fails=$((fails + 1))
    echo "FAIL $name: files appeared beside the programs:"
    diff "$outdir/$name.files-before" "$outdir/$name.files-after"
fi
echo "$name: $(wc -l <"$gen/rows") rows run in $ran s, $fails failed"
[ "$fails" -eq 0 ]
