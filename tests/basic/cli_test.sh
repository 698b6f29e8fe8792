#!/bin/sh
# cli_test.sh RAYMITE OUTDIR - the raymite command line: --version, --help,
# a missing file, an unknown option, the "run" form and program arguments.
set -u
r=$1
out=$2
mkdir -p "$out"
fail=0
check() { # description, expected status, command...
    desc=$1 want=$2
    shift 2
    "$@" >"$out/cli.stdout" 2>"$out/cli.stderr" </dev/null
    st=$?
    if [ "$st" != "$want" ]; then
        echo "FAIL $desc: status $st, expected $want"
        cat "$out/cli.stdout" "$out/cli.stderr"
        fail=1
    fi
}
check "--version" 0 "$r" --version
grep -q '^raymite [0-9]' "$out/cli.stdout" || { echo "FAIL --version text"; fail=1; }
check "--help" 0 "$r" --help
grep -q 'usage: raymite run' "$out/cli.stdout" || { echo "FAIL --help text"; fail=1; }
check "missing file" 1 "$r" /nonexistent/prog.bas
[ "$(wc -l <"$out/cli.stderr")" -eq 1 ] || { echo "FAIL missing file: not one line"; fail=1; }
grep -q "cannot read '/nonexistent/prog.bas'" "$out/cli.stderr" || { echo "FAIL missing file text"; fail=1; }
check "unknown option" 2 "$r" --bogus x.bas
printf 'PRINT "ok"\n' >"$out/cli_ok.bas"
check "run form" 0 "$r" run --headless "$out/cli_ok.bas" extra args
[ "$(cat "$out/cli.stdout")" = "ok" ] || { echo "FAIL run form output"; fail=1; }
check "bare form" 0 "$r" "$out/cli_ok.bas"
# --report: FRAMEBUFFER WAIT moves the clock to the next 1/60 s and each
# CLS in between draws on N, so 5 rounds present 5 frames, end at 5/60 s
printf 'FOR i = 1 TO 5\n  CLS\n  FRAMEBUFFER WAIT\nNEXT\nPAUSE 1\n' >"$out/cli_rep.bas"
check "--report" 0 "$r" --headless --report "$out/cli_rep.bas"
grep -q '^raymite: report: 5 frames, [0-9]* statements, 0.08[34] s clock, the program ended$' "$out/cli.stderr" ||
    { echo "FAIL --report line"; cat "$out/cli.stderr"; fail=1; }
check "--report at --frames" 0 "$r" --headless --report --frames 3 "$out/cli_rep.bas"
grep -q '^raymite: report: 3 frames, .* --frames reached$' "$out/cli.stderr" ||
    { echo "FAIL --report --frames line"; cat "$out/cli.stderr"; fail=1; }
check "no program: the prompt, ended by the end of input" 0 "$r"
grep -q "^PicoMiteVGA MMBasic" "$out/cli.stdout" || { echo "FAIL no program: no banner"; fail=1; }
# Ctrl-C: SIGINT stops a looping program with status 130, nothing printed
printf 'DO\n  x = x + 1\nLOOP\n' >"$out/cli_loop.bas"
"$r" "$out/cli_loop.bas" >"$out/cli.stdout" 2>"$out/cli.stderr" &
pid=$!
# again until it ends: a signal that lands while the program is still
# starting (slow under ASan) can be taken before the run begins
for _ in 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20; do
    sleep 0.3
    kill -INT "$pid" 2>/dev/null || break
    sleep 0.2
    case $(ps -o stat= -p "$pid" 2>/dev/null) in "" | Z*) break ;; esac
done
wait "$pid"
st=$?
[ "$st" = 130 ] || { echo "FAIL SIGINT: status $st, expected 130"; fail=1; }
[ -s "$out/cli.stderr" ] && { echo "FAIL SIGINT: stderr not empty"; fail=1; }
exit $fail
