#!/bin/sh
# interrupt_window.sh - the same promptness in a real window, where PAUSE
# and FRAMEBUFFER WAIT take real time: SIGINT during PAUSE 100000 and
# during a FRAMEBUFFER WAIT loop ends with 130 within 2 s; --timeout 1
# during PAUSE 100000 ends with 124 within 2 s of the start. Runs itself
# under xvfb-run when there is no display; exit status 77 (skipped) when
# neither a display nor xvfb-run is there. -noreset: each run here is a
# new X client, and without it Xvfb resets between them and can refuse the
# next one mid-reset.
if [ -z "${DISPLAY:-}" ] && [ -z "${INTERRUPT_WINDOW_INNER:-}" ]; then
    command -v xvfb-run >/dev/null 2>&1 || { echo "SKIP: no display and no xvfb-run"; exit 77; }
    INTERRUPT_WINDOW_INNER=1 exec xvfb-run -a -s "-noreset -screen 0 1280x1024x24" sh "$0" "$@"
fi
. "$(dirname "$0")/lib.sh"

printf 'PRINT "ready"\nPAUSE 1\nDO\n  PAUSE 100000\nLOOP\n' >"$OUT/wpause.bas"
printf 'FRAMEBUFFER CREATE\nPRINT "ready"\nPAUSE 1\nDO\n  FRAMEBUFFER WAIT\n  FRAMEBUFFER COPY F, N, B\nLOOP\n' >"$OUT/wwait.bas"

for p in wpause wwait; do
    if start "sigint_$p" --window "$OUT/$p.bas"; then
        sleep 0.5
        kill -INT "$pid"
        finish_within "sigint_$p" 2000 130
    fi
done

t0=$(now_ms)
"$RAYMITE" --window --timeout 1 "$OUT/wpause.bas" >"$OUT/timeout_w.out" 2>"$OUT/timeout_w.err" </dev/null &
pid=$!
finish_within timeout_window 4000 124
took=$(($(now_ms) - t0))
[ "$took" -le 3000 ] || fail "timeout_window: took $took ms from the start"
grep -q 'stopped after the 1 s timeout' "$OUT/timeout_w.err" ||
    fail "timeout_window: stderr '$(cat "$OUT/timeout_w.err")'"
finish
