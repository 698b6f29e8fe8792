# check.awk - asserts the outcome of every matrix row already run by
# run_matrix.sh: awk -v gen=DIR -f check.awk DIR/rows
# Reads DIR/status ("NNN STATUS" a row) and each row's NNN.want, NNN.out,
# NNN.err; writes NNN.before/NNN.after (error rows) or NNN.values/
# NNN.expect (ok rows) for a look after a failure; prints one FAIL line per
# failing row, named by its table line, section and class; writes the
# number of failing rows to DIR/failed.

# The lines of a file into arr[1..n]; returns n (0 for an empty or missing
# file).
function slurp(path, arr,    n, l) {
    n = 0
    while ((getline l < path) > 0)
        arr[++n] = l
    close(path)
    return n
}

function dump_lines(path, arr, from, to,    i) {
    printf "" > path
    for (i = from; i <= to; i++)
        print arr[i] > path
    close(path)
}

# Assertions of an error row; returns "" or what is wrong.
function check_error(id, st,    w, o, e, nw, no, ne, msg, report, i, marks, errline, d0, d1, nb, na, k, diffs) {
    nw = slurp(gen "/" id ".want", w)
    msg = w[2]
    report = w[3]
    ne = slurp(gen "/" id ".err", e)
    no = slurp(gen "/" id ".out", o)
    if (st != 1)
        return "exit status " st ", expected 1"
    if (ne != 2 || e[1] != report || e[2] != "Error : " msg)
        return "error report differs: expected '" report "' / 'Error : " msg "'"
    marks = 0
    for (i = 1; i <= no; i++)
        if (substr(o[i], 1, 8) == "@@error ") {
            marks++
            if (!errline)
                errline = i
        }
    if (marks != 1)
        return "the trapped call left no MM.ERRMSG$ line"
    if (o[errline] != "@@error " msg)
        return "MM.ERRMSG$ of the trapped call: '" substr(o[errline], 9) "'"
    # before: after the first @@dump up to the @@error line; after: the rest
    d0 = 0
    for (i = 1; i < errline; i++)
        if (o[i] == "@@dump") {
            d0 = i
            break
        }
    d1 = d0 ? errline - 1 : 0
    dump_lines(gen "/" id ".before", o, d0 ? d0 + 1 : 1, d1)
    dump_lines(gen "/" id ".after", o, errline + 1, no)
    nb = d0 ? d1 - d0 : 0
    na = no - errline
    if (nb <= 0)
        return "no state dump"
    diffs = ""
    k = 0
    for (i = 1; i <= (nb > na ? nb : na) && k < 20; i++) {
        if (i > nb || i > na || o[d0 + i] != o[errline + i]) {
            k++
            diffs = diffs "\n  line " i ": before '" (i <= nb ? o[d0 + i] : "(none)") \
                "' / after '" (i <= na ? o[errline + i] : "(none)") "'"
        }
    }
    if (k)
        return "state changed by the rejected call:" diffs
    return ""
}

# Assertions of an ok row; returns "" or what is wrong.
function check_ok(id, st,    w, o, e, nw, no, ne, i, c, nv, v, x, vpath, xpath, bad) {
    nw = slurp(gen "/" id ".want", w)
    ne = slurp(gen "/" id ".err", e)
    no = slurp(gen "/" id ".out", o)
    c = 0
    for (i = 1; i <= no; i++)
        if (o[i] == "@@check") {
            c = i
            break
        }
    vpath = gen "/" id ".values"
    xpath = gen "/" id ".expect"
    printf "" > vpath
    printf "" > xpath
    nv = 0
    if (c)
        for (i = c + 1; i <= no; i++) {
            v[++nv] = o[i]
            gsub(/^[ \t]+|[ \t]+$/, "", v[nv])
            print v[nv] > vpath
        }
    for (i = 2; i <= nw; i++) {
        x[i - 1] = w[i]
        if (match(x[i - 1], /.* => /))
            x[i - 1] = substr(x[i - 1], RSTART + RLENGTH)
        print x[i - 1] > xpath
    }
    close(vpath)
    close(xpath)
    if (st != 0)
        return "exit status " st ", expected 0"
    if (ne > 0)
        return "unexpected stderr"
    if (!c)
        return "the checks did not run"
    bad = nv != nw - 1
    for (i = 1; i < nw && !bad; i++)
        bad = v[i] != x[i]
    if (bad) {
        bad = "checks differ (expression => expected / got):"
        for (i = 2; i <= nw; i++)
            bad = bad "\n" w[i] "  got: " (i - 1 <= nv ? v[i - 1] : "")
        return bad
    }
    return ""
}

BEGIN {
    FS = "|"
    n = 0
    while ((getline l < (gen "/status")) > 0) {
        split(l, p, " ")
        status[p[1]] = p[2]
    }
    close(gen "/status")
    fails = 0
}

{
    id = $1
    where = $2
    section = $3
    cls = $4
    prog = gen "/" id ".bas"
    if (!(id in status)) {
        problem = "the row did not run"
    } else {
        getline kind < (gen "/" id ".want")
        close(gen "/" id ".want")
        problem = kind == "error" ? check_error(id, status[id]) : check_ok(id, status[id])
    }
    if (problem != "") {
        fails++
        print "FAIL " where " [" section "] " cls " (" prog "): " problem
        ne = slurp(gen "/" id ".err", errs)
        for (i = 1; i <= ne && i <= 5; i++)
            print "    stderr: " errs[i]
    }
}

END {
    print fails > (gen "/failed")
    close(gen "/failed")
}
