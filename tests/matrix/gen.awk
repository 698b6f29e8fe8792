# gen.awk - turns one matrix table (*.tab) into one BASIC program per row
# plus what the row expects; see docs/hostile-input.md for the format.
#   awk -v classes=classes.txt -v lib=lib.bas -v out=DIR -v table=NAME -v dir=TABLEDIR -f gen.awk TABLE
# Writes DIR/NNN.bas, DIR/NNN.want, DIR/coverage (SECTION|CLASS|E/O/n/a|how)
# and DIR/rows (NNN|where). A table that breaks the format, a class that is
# not in classes.txt, or a section that leaves a class without a row or an
# `na` line stops it with "TABLE ERROR" and exit status 2.

function die(msg) {
    printf "TABLE ERROR %s:%d: %s\n", table, NR, msg > "/dev/stderr"
    failed = 1
    exit 2
}

function trim(s) {
    sub(/^[ \t]+/, "", s)
    sub(/[ \t]+$/, "", s)
    return s
}

# The default dumps, or the section's own.
function dumps_now() {
    return sec_dump != "" ? sec_dump : tab_dump
}

# Ends a section: every class needs a row, a section `na` or a table `%na`.
function close_section(    c, k) {
    if (section == "")
        return
    for (k = 1; k <= nclasses; k++) {
        c = class_list[k]
        if (c in sec_rows && c in sec_na)
            die("section '" section "': class " c " has rows and an na line")
        if (c in sec_rows)
            continue
        if (c in sec_na)
            print section "|" c "|n/a|" sec_na[c] >> coverage
        else if (c in tab_na)
            print section "|" c "|n/a|" tab_na[c] >> coverage
        else
            die("section '" section "' ends without a row or an na line for class " c)
    }
    section = ""
}

function mark_na(list, reason, arr,    n, parts, i, c) {
    if (reason == "")
        die("an na line needs a reason")
    n = split(list, parts, ",")
    for (i = 1; i <= n; i++) {
        c = trim(parts[i])
        if (!(c in known))
            die("unknown class '" c "'")
        arr[c] = reason
    }
}

function emit_dumps(f, list,    n, parts, i) {
    print "SUB MxDumps" > f
    n = split(list, parts, " ")
    for (i = 1; i <= n; i++) {
        if (parts[i] == "ray") print "  MxDumpRay" > f
        else if (parts[i] == "gfx") print "  MxDumpGfx" > f
        else if (parts[i] == "fb") print "  MxDumpFb" > f
        else if (parts[i] == "sprites") print "  MxDumpSprites" > f
        else if (parts[i] == "render") print "  MxDumpRender" > f
        else if (parts[i] == "buffers") print "  MxDumpBuffers" > f
        else die("unknown dump '" parts[i] "'")
    }
    print "END SUB" > f
}

# Writes the program of one row; returns the line number of the last
# (untrapped) copy of the statement for error rows.
function emit_row(cls, pre, stmt, kind, rest,    f, w, lineno, n, i, checks, parts, e, v, p) {
    nrow++
    id = sprintf("%03d", nrow)
    f = out "/" id ".bas"
    w = out "/" id ".want"
    lineno = 0
    print "' matrix " table ":" NR " [" section "] " cls > f; lineno++
    print "DIM MxOut$(700) LENGTH 250" > f; lineno++
    print "DIM MxC$(8) LENGTH 250" > f; lineno++
    print "MxN = 0" > f; lineno++
    if (!(sec_setup in setup_text))
        die("setup '" sec_setup "' is not defined")
    n = setup_lines[sec_setup]
    for (i = 1; i <= n; i++) {
        print setup_line[sec_setup, i] > f; lineno++
    }
    if (pre != "") {
        print pre > f; lineno++
    }
    if (kind == "error") {
        print "MxDumps" > f; lineno++
        print "ON ERROR SKIP" > f; lineno++
        print stmt > f; lineno++
        print "MxPut \"@@error \" + MM.ERRMSG$" > f; lineno++
        print "MxDumps" > f; lineno++
        print "MxPrintAll" > f; lineno++
        print stmt > f; lineno++
        errline = lineno
        print "PRINT \"@@not reached\"" > f; lineno++
        print "END" > f
        print "error" > w
        print rest > w
        print "[" errline "] " stmt > w
    } else {
        print stmt > f; lineno++
        n = split(rest, checks, " ; ")
        if (n > 8)
            die("at most 8 checks a row")
        print "ok" > w
        for (i = 1; i <= n; i++) {
            p = index(checks[i], " => ")
            if (p == 0)
                die("an ok check is 'EXPR => VALUE': " checks[i])
            e = trim(substr(checks[i], 1, p - 1))
            v = trim(substr(checks[i], p + 4))
            if (v ~ /^".*"$/) {
                print "MxC$(" i ") = " e > f
                v = substr(v, 2, length(v) - 2)
            } else {
                print "MxC$(" i ") = STR$(" e ")" > f
            }
            print e " => " v > w
        }
        print "PRINT" > f
        print "PRINT \"@@check\"" > f
        for (i = 1; i <= n; i++)
            print "PRINT MxC$(" i ")" > f
        print "END" > f
    }
    emit_dumps(f, dumps_now())
    while ((getline p < lib) > 0)
        print p > f
    close(lib)
    close(f)
    close(w)
    print id "|" table ":" NR "|" section "|" cls >> rowsfile
}

BEGIN {
    while ((getline line < classes) > 0) {
        if (line ~ /^#/ || line ~ /^[ \t]*$/)
            continue
        split(line, parts, /[ \t]+/)
        if (parts[1] ~ /^\?/) {
            known[substr(parts[1], 2)] = 1
            continue
        }
        nclasses++
        class_list[nclasses] = parts[1]
        known[parts[1]] = 1
    }
    close(classes)
    coverage = out "/coverage"
    rowsfile = out "/rows"
    printf "" > coverage
    printf "" > rowsfile
    in_setup = ""
}

# A setup block: BASIC lines up to %end, used verbatim.
in_setup != "" {
    if ($0 ~ /^%end[ \t]*$/) {
        in_setup = ""
        next
    }
    setup_lines[in_setup]++
    setup_line[in_setup, setup_lines[in_setup]] = $0
    next
}

/^[ \t]*#/ || /^[ \t]*$/ { next }

/^%setup / {
    name = trim(substr($0, 8))
    if (name in setup_text)
        die("setup '" name "' defined twice")
    setup_text[name] = 1
    setup_lines[name] = 0
    in_setup = name
    next
}

# %include FILE: the %setup blocks of FILE (beside the table), nothing else.
/^%include / {
    inc = dir "/" trim(substr($0, 10))
    cur = ""
    while ((getline l < inc) > 0) {
        if (cur != "") {
            if (l ~ /^%end[ \t]*$/)
                cur = ""
            else {
                setup_lines[cur]++
                setup_line[cur, setup_lines[cur]] = l
            }
        } else if (l ~ /^%setup /) {
            cur = trim(substr(l, 8))
            if (cur in setup_text)
                die("setup '" cur "' defined twice (" inc ")")
            setup_text[cur] = 1
            setup_lines[cur] = 0
        } else if (l !~ /^[ \t]*#/ && l !~ /^[ \t]*$/) {
            die("an include file holds only %setup blocks: " inc)
        }
    }
    close(inc)
    if (cur != "")
        die("setup '" cur "' has no %end (" inc ")")
    next
}

/^%na / {
    rest = trim(substr($0, 5))
    sp = index(rest, " ")
    if (sp == 0)
        die("%na CLASSES reason")
    mark_na(substr(rest, 1, sp - 1), trim(substr(rest, sp + 1)), tab_na)
    next
}

/^%dump / { tab_dump = trim(substr($0, 7)); next }

/^== / {
    close_section()
    section = trim(substr($0, 4))
    if (section in seen_section)
        die("section '" section "' appears twice")
    seen_section[section] = 1
    delete sec_rows
    delete sec_na
    sec_dump = ""
    sec_setup = ""
    next
}

section == "" { die("a row outside any == section") }

/^setup / { sec_setup = trim(substr($0, 7)); next }

/^dump / { sec_dump = trim(substr($0, 6)); next }

/^na / {
    rest = trim(substr($0, 4))
    sp = index(rest, " ")
    if (sp == 0)
        die("na CLASSES reason")
    mark_na(substr(rest, 1, sp - 1), trim(substr(rest, sp + 1)), sec_na)
    next
}

{
    line = $0
    cls = $1
    base = cls
    sub(/\..*/, "", base)
    if (!(base in known))
        die("unknown class '" base "'")
    if (sec_setup == "")
        die("section '" section "' has rows before its setup line")
    body = trim(substr(line, length(cls) + 1))
    p = index(body, " -> ")
    if (p == 0)
        die("a row is 'CLASS [PRE :: ] STATEMENT -> error MSG | ok CHECKS'")
    left = trim(substr(body, 1, p - 1))
    outcome = trim(substr(body, p + 4))
    pre = ""
    q = index(left, " :: ")
    if (q > 0) {
        pre = trim(substr(left, 1, q - 1))
        left = trim(substr(left, q + 4))
    }
    if (outcome ~ /^error /) {
        kind = "error"
        rest = trim(substr(outcome, 7))
    } else if (outcome ~ /^ok /) {
        kind = "ok"
        rest = trim(substr(outcome, 4))
    } else {
        die("the outcome is 'error MESSAGE' or 'ok EXPR => VALUE [; ...]'")
    }
    if (rest == "")
        die("an outcome needs a message or at least one check")
    sec_rows[base] = 1
    emit_row(cls, pre, left, kind, rest)
    tag = kind == "error" ? "E" : "O"
    print section "|" base "|" tag "|" left >> coverage
}

END {
    if (failed)
        exit 2
    if (in_setup != "")
        die("setup '" in_setup "' has no %end")
    close_section()
    if (failed)
        exit 2
}
