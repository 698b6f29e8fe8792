#!/bin/sh
# summary.sh OUTDIR/TABLE... - the coverage of generated matrix tables as a
# markdown table: one line per section (command or function), one column
# per class of classes.txt; a cell is the number of rows asserting an error
# (E) and an accepted result (O), or "-" where the class does not apply
# (the reasons are in the tables). Totals follow.
set -u
here=$(cd "$(dirname "$0")" && pwd)
classes=$(grep -v -e '^#' -e '^?' -e '^[[:space:]]*$' "$here/classes.txt" | awk '{ print $1 }')
for d in "$@"; do
    cat "$d/coverage"
done | awk -v classes="$classes" '
BEGIN {
    n = split(classes, cls, "\n")
    printf "| command |"
    for (i = 1; i <= n; i++) printf " %s |", cls[i]
    printf " other |\n|---|"
    for (i = 1; i <= n; i++) printf "---|"
    printf "---|\n"
}
{
    split($0, f, "|")
    sec = f[1]; c = f[2]; how = f[3]
    if (!(sec in seen)) { seen[sec] = 1; order[++nsec] = sec }
    if (how == "n/a") { na[sec, c] = 1; nna++ ; next }
    rows++
    if (how == "E") { e[sec, c]++; erows++ } else { o[sec, c]++; orows++ }
    known = 0
    for (i = 1; i <= n; i++) if (cls[i] == c) known = 1
    if (!known) other[sec]++
}
END {
    for (s = 1; s <= nsec; s++) {
        sec = order[s]
        printf "| %s |", sec
        for (i = 1; i <= n; i++) {
            c = cls[i]
            if ((sec, c) in na) { printf " - |"; continue }
            cell = ""
            if ((sec, c) in e) cell = e[sec, c] "E"
            if ((sec, c) in o) cell = cell (cell != "" ? " " : "") o[sec, c] "O"
            printf " %s |", cell
            cells++
        }
        printf " %s |\n", (sec in other) ? other[sec] : ""
    }
    printf "\n%d commands/functions x %d classes: %d cells asserted, %d not applicable;\n", nsec, n, cells, nna
    printf "%d rows asserted (%d error rows with message, line and unchanged state; %d accepted/clamped rows with their values).\n", rows, erows, orows
}'
