#!/bin/sh
# run_matrix.sh RAYMITE TABLE.tab OUTDIR - the bad-input matrix for one
# table: gen.awk writes one program per row, each runs headless in a fresh
# empty current directory, and the row's outcome is asserted:
#   error rows: exit status 1; stderr exactly "[N] statement" (N the line of
#     the untrapped copy) and "Error : MESSAGE"; MM.ERRMSG$ of the trapped
#     copy is MESSAGE; the state dump before the call equals the one after.
#   ok rows: exit status 0, empty stderr, each check prints its value.
# Afterwards the current directory must still be empty and the program
# folder must hold only what the generator wrote (raymite writes nothing it
# was not asked to). run_matrix.sh --summary OUTDIR... prints the coverage
# table of tables already generated.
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
fails=0
rows=0
while IFS='|' read -r id where section cls; do
    rows=$((rows + 1))
    prog="$gen/$id.bas"
    want="$gen/$id.want"
    got="$gen/$id.out"
    err="$gen/$id.err"
    (cd "$cwd" && exec "$raymite" --headless --seed 1 --timeout 60 "$prog") \
        >"$got" 2>"$err" </dev/null
    st=$?
    kind=$(sed -n 1p "$want")
    problem=""
    if [ "$kind" = error ]; then
        msg=$(sed -n 2p "$want")
        report=$(sed -n 3p "$want")
        marks=$(grep -c '^@@error ' "$got")
        if [ "$st" != 1 ]; then
            problem="exit status $st, expected 1"
        elif [ "$(sed -n 1p "$err")" != "$report" ] ||
             [ "$(sed -n 2p "$err")" != "Error : $msg" ] ||
             [ "$(wc -l <"$err")" -ne 2 ]; then
            problem="error report differs: expected '$report' / 'Error : $msg'"
        elif [ "$marks" != 1 ]; then
            problem="the trapped call left no MM.ERRMSG\$ line"
        elif [ "$(grep '^@@error ' "$got")" != "@@error $msg" ]; then
            problem="MM.ERRMSG\$ of the trapped call: '$(grep '^@@error ' "$got" | cut -c9-)'"
        else
            awk '/^@@error / { exit } f { print } /^@@dump$/ { f = 1 }' "$got" >"$gen/$id.before"
            awk 'f { print } /^@@error / { f = 1 }' "$got" >"$gen/$id.after"
            if [ ! -s "$gen/$id.before" ]; then
                problem="no state dump"
            elif ! cmp -s "$gen/$id.before" "$gen/$id.after"; then
                problem="state changed by the rejected call:
$(diff "$gen/$id.before" "$gen/$id.after" | head -20)"
            fi
        fi
    else
        awk 'f { print } /^@@check$/ { f = 1 }' "$got" | sed 's/^[ \t]*//; s/[ \t]*$//' >"$gen/$id.values"
        sed 1d "$want" | sed 's/.* => //' >"$gen/$id.expect"
        if [ "$st" != 0 ]; then
            problem="exit status $st, expected 0"
        elif [ -s "$err" ]; then
            problem="unexpected stderr"
        elif ! grep -q '^@@check$' "$got"; then
            problem="the checks did not run"
        elif ! cmp -s "$gen/$id.values" "$gen/$id.expect"; then
            problem="checks differ (expression => expected / got):
$(sed 1d "$want" | paste -d'|' - "$gen/$id.values" | sed 's/|/  got: /')"
        fi
    fi
    if [ -n "$problem" ]; then
        fails=$((fails + 1))
        echo "FAIL $where [$section] $cls ($prog): $problem"
        sed 's/^/    stderr: /' "$err" | head -5
    fi
done <"$gen/rows"

# nothing written into the current directory or beside the programs
if [ -n "$(ls -A "$cwd")" ]; then
    fails=$((fails + 1))
    echo "FAIL $name: files appeared in the current directory: $(ls -A "$cwd")"
fi
ls "$gen" | grep -v -E '^[0-9]+\.(out|err|before|after|values|expect)$' | sort \
    >"$outdir/$name.files-after"
if ! cmp -s "$outdir/$name.files-before" "$outdir/$name.files-after"; then
    fails=$((fails + 1))
    echo "FAIL $name: files appeared beside the programs:"
    diff "$outdir/$name.files-before" "$outdir/$name.files-after"
fi
echo "$name: $rows rows, $fails failed"
[ "$fails" -eq 0 ]
