#!/bin/sh
# interrupt.sh - Ctrl-C and --timeout stop a headless run promptly: SIGINT
# half a second into an endless loop, an endless PAUSE and a tight RAY
# RENDER loop must end the program with exit status 130 within 2 s (and
# print nothing, like the firmware); --timeout 1 on the same programs must
# end it with 124 and one line on stderr, within 2 s of the start.
. "$(dirname "$0")/lib.sh"

progs="loop pause render string"
write_prog() { # NAME -> $OUT/NAME.bas
    case $1 in
    loop) printf 'PRINT "ready"\nPAUSE 1\nDO\n  x = x + 1\nLOOP\n' ;;
    pause) printf 'PRINT "ready"\nPAUSE 1\nDO\n  PAUSE 100000\nLOOP\n' ;;
    render)
        printf 'MODE 2\nDIM INTEGER m%%(255)\nFOR i = 0 TO 15: m%%(i) = 1: m%%(240 + i) = 1: NEXT i\n'
        printf 'RAY MAP 16, 16, m%%()\nRAY CAMERA 8, 8, 0\nPRINT "ready"\nPAUSE 1\n'
        printf 'DO\n  RAY RENDER\n  RAY TURN 1\nLOOP\n' ;;
    string) printf 'PRINT "ready"\nPAUSE 1\nDO\n  s$ = STRING$(200, "a") + LEFT$(s$, 50)\nLOOP\n' ;;
    esac >"$OUT/$1.bas"
}

for p in $progs; do
    write_prog "$p"
    if start "sigint_$p" --headless "$OUT/$p.bas"; then
        sleep 0.5
        kill -INT "$pid"
        finish_within "sigint_$p" 2000 130
        [ -s "$OUT/sigint_$p.err" ] && fail "sigint_$p: printed on stderr: $(cat "$OUT/sigint_$p.err")"
    fi
done

for p in $progs; do
    t0=$(now_ms)
    "$RAYMITE" --headless --timeout 1 "$OUT/$p.bas" >"$OUT/timeout_$p.out" 2>"$OUT/timeout_$p.err" </dev/null &
    pid=$!
    finish_within "timeout_$p" 4000 124
    took=$(($(now_ms) - t0))
    [ "$took" -le 2000 ] || fail "timeout_$p: took $took ms from the start, more than 2000"
    [ "$(cat "$OUT/timeout_$p.err")" = "raymite: stopped after the 1 s timeout" ] ||
        fail "timeout_$p: stderr '$(cat "$OUT/timeout_$p.err")'"
done
finish
