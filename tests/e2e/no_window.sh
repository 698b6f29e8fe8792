#!/bin/sh
# no_window.sh - --window where no window can open fails at once, in one
# line, before the program runs (exit status 2): with no display named,
# and with an X display that nothing answers on. Without --window the
# same run goes headless with nothing on stderr (no messages from SDL's
# other video drivers, no invisible "offscreen" window).
. "$(dirname "$0")/lib.sh"
dir="$OUT/no_window"
rm -rf "$dir"
mkdir -p "$dir"
cd "$dir" || exit 1
printf 'PRINT "ran"\n' >prog.bas

# a display number with no server: no socket and no lock file for it
n=917
while [ -e "/tmp/.X11-unix/X$n" ] || [ -e "/tmp/.X$n-lock" ]; do n=$((n + 1)); done

# run NAME ENV...: raymite with only ENV (and PATH, HOME) in its
# environment; $st, NAME.out, NAME.err
run() {
    name=$1
    shift
    env -i PATH="$PATH" HOME="$dir" "$@" </dev/null >"$name.out" 2>"$name.err"
    st=$?
}

run unset "$RAYMITE" --window prog.bas
expect "no display: status" 2 "$st"
expect "no display: stderr" "raymite: cannot open a window: no display (DISPLAY and WAYLAND_DISPLAY are not set)" "$(cat unset.err)"
expect "no display: stdout" "" "$(cat unset.out)"

run dead DISPLAY=":$n" "$RAYMITE" --window prog.bas
expect "dead display: status" 2 "$st"
expect "dead display: lines on stderr" 1 "$(wc -l <dead.err)"
grep -q "^raymite: cannot open a window on DISPLAY=:$n: " dead.err ||
    fail "dead display: stderr '$(cat dead.err)'"
expect "dead display: stdout" "" "$(cat dead.out)"

run auto DISPLAY=":$n" "$RAYMITE" prog.bas
expect "dead display, automatic: status" 0 "$st"
expect "dead display, automatic: stdout" ran "$(cat auto.out)"
expect "dead display, automatic: stderr" "" "$(cat auto.err)"
finish
