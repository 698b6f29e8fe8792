#!/bin/sh
# tty.sh RAYMITE OUTDIR - the prompt in a real terminal (tmux): a program
# LOADed and RUN, broken with Ctrl-C, a variable printed, CONTINUE, broken
# again, LISTed in Title case, a line edited with the cursor keys, the
# history recalled with Up. The screen is compared with tty.expected.
set -u
r=$1
out=$2
command -v tmux >/dev/null 2>&1 || { echo "SKIP: tmux is not installed"; exit 77; }
mkdir -p "$out/tty.d"
mkdir -p "$out/tty.d/data/raymite/A"
printf 'n = 0\ndo\n  n = n + 1\nloop\n' >"$out/tty.d/data/raymite/A/loop.bas"
s="raymite-tty-$$"
export TMUX_TMPDIR="$out"
tmux -f /dev/null new-session -d -s "$s" -x 60 -y 24 "cd '$out/tty.d' && XDG_STATE_HOME='$out/tty.d/state' XDG_DATA_HOME='$out/tty.d/data' XDG_CONFIG_HOME='$out/tty.d/config' '$r' --headless"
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
keys 'load "loop"' Enter
wait_prompt
keys 'run' Enter
wait_running
sleep 0.2
keys C-c
wait_prompt
keys 'print n > 0' Enter
wait_for " 1"
keys 'continue' Enter
wait_running
sleep 0.2
keys C-c
wait_prompt
keys 'print n > 1000' Enter
keys 'list' Enter
wait_for "Loop"
wait_prompt
keys 'prin 1' Left Left 't' End '+1' Enter
wait_for " 2"
keys Up Enter
i=0
while [ $i -lt 50 ] && [ "$(tmux capture-pane -t "$s" -p | grep -c '^ 2$')" -lt 2 ]; do
    sleep 0.1
    i=$((i + 1))
done
tmux capture-pane -t "$s" -p | sed -e 's/ *$//' | sed -e :a -e '/^\n*$/{$d;N;ba' -e '}' >"$out/tty.screen"
dir=$(dirname "$0")
if ! diff -u "$dir/tty.expected" "$out/tty.screen"; then
    echo "FAIL: the screen differs"
    exit 1
fi
exit 0
