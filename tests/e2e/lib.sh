# lib.sh - shared by the e2e scripts: the environment CTest sets (RAYMITE,
# PROBE, EXAMPLES, E2E, OUT), a failure counter, and golden frame hashes
# (golden.txt: "NAME HASH" lines; E2E_UPDATE=1 prints fresh lines instead
# of comparing, for when a rendering change is meant).
set -u
: "${RAYMITE:?}" "${PROBE:?}" "${EXAMPLES:?}" "${E2E:?}" "${OUT:?}"
mkdir -p "$OUT"
failures=0

fail() {
    echo "FAIL: $*"
    failures=$((failures + 1))
}

# expect DESCRIPTION WANT GOT
expect() {
    [ "$2" = "$3" ] || fail "$1: expected '$2', got '$3'"
}

# pixel_is PNG X Y RRGGBB
pixel_is() {
    expect "$1 pixel $2,$3" "$4" "$("$PROBE" png "$1" pixel "$2" "$3")"
}

# golden NAME PNG
golden() {
    got=$("$PROBE" png "$2" hash)
    if [ "${E2E_UPDATE:-0}" = 1 ]; then
        echo "$1 $got"
        return
    fi
    want=$(awk -v n="$1" '$1 == n { print $2 }' "$E2E/golden.txt")
    [ -n "$want" ] || { fail "golden $1: no entry in golden.txt"; return; }
    [ "$want" = "$got" ] || fail "golden $1: frame hash $got, expected $want (see $2)"
}

finish() {
    if [ "$failures" -ne 0 ]; then
        echo "$failures check(s) failed"
        exit 1
    fi
    exit 0
}
