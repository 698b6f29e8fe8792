#!/bin/sh
# continue_tty.sh RAYMITE OUTDIR - Ctrl-C inside a SUB in a real terminal
# (tmux): the program broken while it loops in a SUB, its LOCAL variable
# printed and changed at the prompt, CONTINUE: the SUB goes on with the
# new value, returns to its caller, which prints and ends. Then a break in
# a FUNCTION called from an expression, and CONTINUE: the caller gets the
# function's value. The screen is compared with continue_tty.expected.
set -u
r=$1
out=$2
command -v tmux >/dev/null 2>&1 || { echo "SKIP: tmux is not installed"; exit 77; }
mkdir -p "$out/ctty.d"
mkdir -p "$out/ctty.d/data/raymite/A"
printf 'spin\nPRINT "out"\nPRINT "v"; v(3) < 0\nSUB spin\n  LOCAL k\n  DO\n    k = k + 1\n  LOOP UNTIL k < 0\nEND SUB\nFUNCTION v(a)\n  DO\n    v = v + 1\n  LOOP UNTIL v < 0 OR v > a * 1E9\nEND FUNCTION\n' >"$out/ctty.d/data/raymite/A/spin.bas"
s="raymite-ctty-$$"
export TMUX_TMPDIR="$out"
tmux -f /dev/null new-session -d -s "$s" -x 60 -y 24 "cd '$out/ctty.d' && XDG_STATE_HOME='$out/ctty.d/state' XDG_DATA_HOME='$out/ctty.d/data' XDG_CONFIG_HOME='$out/ctty.d/config' '$r' --headless"
trap 'tmux kill-session -t "$s" 2>/dev/null' EXIT
# wait for the text wanted on the screen (up to 5 s)
wait_for() {
    i=0
    while [ $i -lt 50 ]; do
        tmux capture-pane -t "$s" -p | grep -qF -- "$1" && return 0
        sleep 0.1
        i=$((i + 1))
    done
    echo "FAIL: '$1' never appeared"
    tmux capture-pane -t "$s" -p
    exit 1
}
# wait until the last line on the screen is the bare prompt
wait_prompt() {
    i=0
    while [ $i -lt 50 ]; do
        tmux capture-pane -t "$s" -p | sed '/^ *$/d' | tail -1 | grep -qx '> *' && return 0
        sleep 0.1
        i=$((i + 1))
    done
    echo "FAIL: no prompt"
    tmux capture-pane -t "$s" -p
    exit 1
}
# wait until a program runs: the prompt's terminal modes while it edits a
# line have ISIG off, while a program runs on (Ctrl-C is then SIGINT)
wait_running() {
    tty=$(tmux display -p -t "$s" '#{pane_tty}')
    i=0
    while [ $i -lt 50 ]; do
        stty -F "$tty" -a 2>/dev/null | grep -qw -- '-isig' || return 0
        sleep 0.1
        i=$((i + 1))
    done
    echo "FAIL: the program did not start"
    exit 1
}
keys() { tmux send-keys -t "$s" "$@"; }
wait_prompt
keys 'load "spin"' Enter
wait_prompt
keys 'run' Enter
wait_running
sleep 0.3
keys C-c
wait_prompt
keys 'print k > 0' Enter
wait_for " 1"
keys 'k = -5' Enter
wait_prompt
keys 'continue' Enter
wait_running
sleep 0.3
keys C-c
wait_prompt
keys 'print a; v > 0' Enter
wait_for " 3 1"
keys 'v = -10' Enter
wait_prompt
keys 'continue' Enter
wait_for "v = -10"; wait_prompt
wait_prompt
keys 'continue' Enter
wait_for "Cannot continue"
wait_prompt
tmux capture-pane -t "$s" -p | sed -e 's/ *$//' | sed -e :a -e '/^\n*$/{$d;N;ba' -e '}' >"$out/continue_tty.screen"
dir=$(dirname "$0")
if ! diff -u "$dir/continue_tty.expected" "$out/continue_tty.screen"; then
    echo "FAIL: the screen differs"
    exit 1
fi
exit 0
