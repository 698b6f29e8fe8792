#!/bin/sh
# check_table.sh RAYMITE COMMANDS_MD SRC_DIR - keeps docs/commands.md true:
#  1. every row marked implemented, simulated or hardware error names a test;
#  2. every test it names (a path under tests/ or port/) exists: a folder, a
#     file, or NAME.bas;
#  3. every name the interpreter accepts (raymite --list-names) has a row.
#     A command X is also covered by a row "X(" (the firmware spells its
#     assignment commands BYTE( FLAG( LMID( PIN( so) or by rows "X ..." (its
#     sub-commands, ARRAY SET); a keyword by rows "X ..." (SELECT CASE) or,
#     when it has two words, by its first word's row (CONTINUE DO).
# Prints each problem on its own line; exit 1 if there is any.
set -u
raymite=$1
doc=$2
src=$3
tmp=${TMPDIR:-/tmp}/check_table.$$
trap 'rm -f "$tmp".*' EXIT

# rows: "name<TAB>status<TAB>tests" for every table row after the header
awk -F'|' '
    /^\| name \| kind \|/ { intable = 1; next }
    /^\|---/ { next }
    intable && /^\|/ {
        name = $2; status = $4; tests = $5
        gsub(/^ +| +$/, "", name); gsub(/^ +| +$/, "", status); gsub(/^ +| +$/, "", tests)
        gsub(/\\\\/, "\\", name)
        print name "\t" status "\t" tests
        next
    }
    { intable = 0 }
' "$doc" > "$tmp.rows"

fail=0
nrows=$(wc -l < "$tmp.rows")
if [ "$nrows" -lt 300 ]; then
    echo "only $nrows rows parsed from $doc"
    fail=1
fi

# 1 and 2
while IFS='	' read -r name status tests; do
    case $status in
    implemented|simulated|"hardware error")
        if [ -z "$tests" ]; then
            echo "row '$name' is $status but names no test"
            fail=1
        fi ;;
    implemented*|simulated*|partial|missing|"hardware error"*|"not applicable"*) ;;
    *)
        echo "row '$name' has an unknown status '$status'"
        fail=1 ;;
    esac
    old_ifs=$IFS
    IFS=','
    for t in $tests; do
        t=$(echo "$t" | sed 's/^ *//; s/ *$//')
        case $t in
        tests/*|port/*)
            if [ ! -e "$src/$t" ] && [ ! -e "$src/$t.bas" ]; then
                echo "row '$name' names '$t', which does not exist"
                fail=1
            fi ;;
        esac
    done
    IFS=$old_ifs
done < "$tmp.rows"

# 3
cut -f1 "$tmp.rows" | sort -u > "$tmp.names"
if ! "$raymite" --headless --list-names > "$tmp.list"; then
    echo "raymite --list-names failed"
    exit 1
fi
nlist=$(wc -l < "$tmp.list")
if [ "$nlist" -lt 100 ]; then
    echo "raymite --list-names printed only $nlist names"
    fail=1
fi
while read -r kind name; do
    if grep -qxF "$name" "$tmp.names"; then
        continue
    fi
    first=${name%% *}
    if [ "$kind" = k ] && [ "$first" != "$name" ] && grep -qxF "$first" "$tmp.names"; then
        continue
    fi
    if [ "$kind" = c ] && grep -qxF "$name(" "$tmp.names"; then
        continue
    fi
    if [ "$kind" != f ] && grep -q "^$name " "$tmp.names"; then
        continue
    fi
    echo "the interpreter accepts '$name' ($kind), which has no row in $doc"
    fail=1
done < "$tmp.list"
exit $fail
